# Benchmark: a 100-UAV MUSCOP mission end to end (bench/muscop/run.sh, docs/performance.md):
# engine, netsim with the full 802.11 PHY/MAC model (dcf_80211, defaults) and the MUSCOP
# agents as separate processes in lockstep, through `swarmsim run`. The thesis's mission
# (4 waypoints, 1.1 km), 100 UAVs on an 8 m ground grid, 10 % of them and the master
# failing 15 m before each of waypoints 1-3 (as scenarios/muscop/scale_100_fail10.yaml).
name: bench_muscop_100_dcf
seed: 7
duration_s: 400
cosim: {timeout_s: 30}
uavs: {count: 100, layout: grid, spacing_m: 8}  # 72 m square: inside the ~110 m range of the default dcf_80211
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: dcf_80211}
outputs: {trajectory_rate_hz: 1}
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
faults:  # goto_index k+1 = waypoint k (muscop's go-tos)
  # waypoint 1: master 44 and 9 others
  - {uav: 44, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 0, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 9, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 90, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 99, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 22, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 27, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 72, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 77, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  - {uav: 50, kind: motor_failure, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}
  # waypoint 2: master 45 and 9 others
  - {uav: 45, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 1, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 8, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 91, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 98, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 13, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 31, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 68, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 86, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  - {uav: 5, kind: motor_failure, near_waypoint_m: 15, goto_index: 3, goto_module: muscop}
  # waypoint 3: master 54 and 9 others
  - {uav: 54, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 2, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 7, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 92, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 97, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 24, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 42, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 57, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 75, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
  - {uav: 39, kind: motor_failure, near_waypoint_m: 15, goto_index: 4, goto_module: muscop}
