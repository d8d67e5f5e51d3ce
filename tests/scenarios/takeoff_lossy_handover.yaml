# 9 UAVs take off over a very lossy channel (10 % loss at 10 m, 30 % at 30 m), then
# hand themselves to the heartbeat module, which flies them a while and lands.
name: takeoff_lossy_handover
seed: 5
duration_s: 400
uavs: {count: 9, layout: grid, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio:
  model: ardusim_80211a
  ardusim: {loss_a_per_m2: 0, loss_b_per_m: 0.01}
modules:
  - module: takeoff
    params: {air_shape: circle, air_spacing_m: 15, altitude_m: 25, procedure: fast_sequential, next_module: heartbeat}
  - module: heartbeat
    params: {hover_s: 5, period_ms: 200}
outputs: {trajectory_rate_hz: 1}
