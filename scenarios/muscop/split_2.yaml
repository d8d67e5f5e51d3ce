# Swarm split-up (thesis §6.3, Fig. 6.1), smallest form: 3 UAVs take off from a
# compact 10 m grid (where every UAV hears every other) into a linear formation
# 100 m apart, with a radio range of 150 m: only the master in the middle hears
# both ends. At waypoint 1 each end drops the other, which it has not heard since
# the start of the flight; between waypoints 1 and 2 the master fails; at
# waypoint 2 each end becomes its own master, and the two sub-swarms finish the
# mission independently.
name: muscop_split_2
seed: 3
duration_s: 400
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 3, layout: grid, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio:
  model: range
  range: {range_m: 150}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 100, altitude_m: 30, procedure: semi_simultaneous, next_module: muscop}
  - module: muscop
    params:
      start: hand_over
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 300, up_m: 30}
        - {east_m: 150, north_m: 600, up_m: 30}
        - {east_m: 0, north_m: 900, up_m: 30}
faults:
  - {uav: 0, kind: motor_failure, at_s: 90}  # the master, halfway between waypoints 1 and 2
