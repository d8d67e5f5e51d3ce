# The normal chain: the distributed take-off (thesis ch. 5) puts 4 UAVs from a ground
# grid into a 50 m linear formation at 30 m and hands them to MUSCOP, which flies the
# thesis mission around the formation centre and lands the swarm near its master.
name: muscop_handover
seed: 7
duration_s: 400
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 4, layout: grid, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 50, altitude_m: 30, procedure: semi_simultaneous, next_module: muscop}
  - module: muscop
    params:
      start: hand_over
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 300, up_m: 30}
        - {east_m: 150, north_m: 600, up_m: 30}
        - {east_m: 0, north_m: 900, up_m: 30}
