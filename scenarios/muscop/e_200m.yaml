# Scenario E: a backup master failing at waypoint 1, the master at waypoint 2, 200 m before the waypoint.
# Thesis §6.3: 4 UAVs in line 50 m apart, 10 m/s, 4 waypoints (waypoint 0 above the
# take-off position, waypoint 3 the landing place). Ground start: UAV 1 is the master
# (closest to the centre, lower id), UAV 2 its backup, UAVs 0 and 3 slaves.
name: muscop_e_200m
seed: 7
duration_s: 300
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 4, layout: line, spacing_m: 50}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: muscop
    params:
      start: ground
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 300, up_m: 30}
        - {east_m: 150, north_m: 600, up_m: 30}
        - {east_m: 0, north_m: 900, up_m: 30}
faults:
  - {uav: 2, kind: motor_failure, near_waypoint_m: 200, goto_index: 2, goto_module: muscop}
  - {uav: 1, kind: motor_failure, near_waypoint_m: 200, goto_index: 3, goto_module: muscop}
