# The reconfiguration of linear_to_mesh_d.yaml on a command from the bus: the swarm
# takes off into the line and hovers there until a Python module, the user's ground
# station, sends `reconfigure` at 55.5 s; the master plans in the next step and the
# swarm becomes the compact mesh (approach D) and lands.
name: reconfig_command_linear_to_mesh_d
seed: 11
duration_s: 400
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 9, layout: grid, spacing_m: 10}
engine:
  near_miss_m: 5
  descent_mps: 2.0
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 25}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 10, altitude_m: 30, procedure: semi_simultaneous, next_module: reconfig}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: D, sectors: 3, sector_offset_m: 5, speed_mps: 5,
             vertical_speed_mps: 2, trigger: command}
  - module: python
    name: ground_station
    params:
      script: ../../bindings/python/examples/reconfigure_command.py
      args: {module: reconfig, at_s: 55.5}
