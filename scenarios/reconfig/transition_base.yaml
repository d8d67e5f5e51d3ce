# Base of thesis Figs. 7.4-7.6 (§7.1.2): 15 UAVs take off into one formation
# 10 m apart at 30 m, then reconfigure into another (approach D, layers 5 m
# apart) and land in their new slots. bench/results/reconfig_cosim.py sets the
# two formations (modules.0.params.air_shape, modules.1.params.shape), the
# number of sectors, and the swarm size for each point.
name: reconfig_transition
seed: 11
duration_s: 1200
cosim: {timeout_s: 60}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 15, layout: grid, spacing_m: 10}
engine:
  near_miss_m: 5
  descent_mps: 2.0
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 0}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 10, altitude_m: 30, procedure: semi_simultaneous, next_module: reconfig}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: D, sectors: 3, sector_offset_m: 5, speed_mps: 5, vertical_speed_mps: 2}
