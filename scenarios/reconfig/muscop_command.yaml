# A reconfiguration on command inside a mission (thesis §7.1): 9 UAVs take off into a
# line 10 m apart at 30 m and fly a MUSCOP mission; a Python module (the user's ground
# station) sends `reconfigure` to MUSCOP at 63.29 s, the moment the master releases
# waypoint 2, so that the slaves, still holding at waypoint 1, have not yet heard the
# release. Every UAV hands itself to the reconfiguration at once, hovering (approach D:
# line -> compact mesh), and MUSCOP flies the rest of the mission in the mesh
# (docs/reconfig.md).
name: reconfig_muscop_command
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
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 100, up_m: 30}
        - {east_m: 100, north_m: 200, up_m: 30}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: D, sectors: 3, next_module: muscop}
  - module: python
    name: ground_station
    params:
      script: ../../bindings/python/examples/reconfigure_command.py
      args: {module: muscop, at_s: 63.29}
