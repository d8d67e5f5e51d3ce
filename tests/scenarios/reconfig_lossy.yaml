# The reconfiguration of scenarios/reconfig/linear_to_mesh_d.yaml over a lossy
# channel (1 % loss per metre: ~10 % at 10 m, ~40 % at 40 m): every message is
# repeated until acknowledged, so the swarm still ends in its mesh. The swarm
# hovers in line until the trigger time, 60 s.
name: reconfig_lossy
seed: 11
duration_s: 400
cosim: {timeout_s: 30}
uavs: {count: 9, layout: grid, spacing_m: 10}
engine:
  near_miss_m: 5
  descent_mps: 2.0
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio:
  model: ardusim_80211a
  ardusim: {loss_a_per_m2: 0, loss_b_per_m: 0.01}
outputs: {trajectory_rate_hz: 0}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 10, altitude_m: 30, procedure: semi_simultaneous, next_module: reconfig}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: D, sectors: 3, trigger_time_s: 60}
