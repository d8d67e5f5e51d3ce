# The reconfiguration inside a mission (thesis §7.1): 9 UAVs take off
# into a line 10 m apart at 30 m and hand themselves to MUSCOP; at waypoint 1
# MUSCOP hands the swarm to the reconfiguration module (approach D: KMA slots,
# 3 sectors, layers 5 m apart), which turns the line into a compact mesh and
# hands it back; MUSCOP flies the rest of the mission in the mesh and lands each
# UAV below its last waypoint.
name: reconfig_muscop_linear_to_mesh
seed: 11
duration_s: 500
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 9, layout: grid, spacing_m: 10}
engine:
  near_miss_m: 5
  descent_mps: 2.0
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 5}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 10, altitude_m: 30, procedure: semi_simultaneous, next_module: muscop}
  - module: muscop
    params:
      start: hand_over
      speed_mps: 5
      land_at: own_slot
      reconfigure_at_waypoint: 1
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 100, up_m: 30}
        - {east_m: 100, north_m: 200, up_m: 30}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: D, sectors: 3, next_module: muscop}
