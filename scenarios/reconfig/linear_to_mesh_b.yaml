# Thesis §7.1.2, Tables 7.1-7.2, approach B: 9 UAVs take off (thesis ch. 5) into a
# linear formation 10 m apart at 30 m, then the master reconfigures them into a
# compact mesh 10 m apart (3 sectors, layers 5 m apart) and the swarm lands in its
# new slots. engine.near_miss_m 5: the engine counts every pair closer than 5 m
# (the thesis's potential collision) on the truth at the physics rate.
name: reconfig_linear_to_mesh_b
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
    params: {shape: mesh, spacing_m: 10, approach: B, sectors: 3, sector_offset_m: 5, speed_mps: 5, vertical_speed_mps: 2}
