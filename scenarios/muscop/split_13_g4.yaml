# Swarm split-up into 4 sub-swarms (thesis §6.3, Figs. 6.1 and 6.6): 13 UAVs take off
# from a compact 10 m matrix (every UAV hears every other during the setup) into the
# split-up formation: the master alone at the centre, the other 12 in 4 groups 125 m
# from it. The radio reaches 150 m, so the master hears every group and the groups do
# not hear each other. At waypoint 1 every UAV drops the groups it has not heard since
# the start of the flight (the master still hears everyone); between waypoints 1 and 2
# (150 m before waypoint 2) the master fails; at waypoint 2 each group promotes its
# own first candidate and the 4 sub-swarms finish the mission independently.
name: muscop_split_13_g4
seed: 5
duration_s: 400
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 13, layout: matrix, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio:
  model: range
  range: {range_m: 150}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: takeoff
    params:
      air_shape: matrix
      air_spacing_m: 10
      air_groups: 4
      air_group_distance_m: 125
      altitude_m: 30
      procedure: semi_simultaneous
      next_module: muscop
  - module: muscop
    params:
      start: hand_over
      speed_mps: 10
      waypoints:  # a straight line north (the thesis: "the path of the UAVs was a straight line")
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 300, up_m: 30}
        - {east_m: 0, north_m: 600, up_m: 30}
        - {east_m: 0, north_m: 900, up_m: 30}
faults:
  # UAV 0, at the centre of the ground matrix, takes the centre slot: the master.
  # goto_module muscop: go-to 3 of the mission = waypoint 2, whatever the take-off flew.
  - {uav: 0, kind: motor_failure, near_waypoint_m: 150, goto_index: 3, goto_module: muscop}
