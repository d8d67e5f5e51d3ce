# 20 UAVs land at once on 20 pads (UAV i on pad i, 5 m from its take-off
# spot), Algorithm 8.2 from 10 m, camera at 5 Hz: the cost of a swarm landing
# (docs/performance.md). bench/landing/run-swarm.sh runs it.
name: landing_swarm20
seed: 1
duration_s: 200
cosim: {timeout_s: 120}
uavs: {count: 20, layout: grid, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.68, baro_sigma_m: 0.1}
  wind: {speed_mps: 3.0, from_deg: 40}
  camera: {enabled: true, rate_hz: 5}
world:
  pads:
    - {x_m: -16, y_m: -12, heading_deg: 0, layout: three_marker}
    - {x_m: -6, y_m: -12, heading_deg: 37, layout: three_marker}
    - {x_m: 4, y_m: -12, heading_deg: 74, layout: three_marker}
    - {x_m: 14, y_m: -12, heading_deg: 111, layout: three_marker}
    - {x_m: 24, y_m: -12, heading_deg: 148, layout: three_marker}
    - {x_m: -16, y_m: -2, heading_deg: 185, layout: three_marker}
    - {x_m: -6, y_m: -2, heading_deg: 222, layout: three_marker}
    - {x_m: 4, y_m: -2, heading_deg: 259, layout: three_marker}
    - {x_m: 14, y_m: -2, heading_deg: 296, layout: three_marker}
    - {x_m: 24, y_m: -2, heading_deg: 333, layout: three_marker}
    - {x_m: -16, y_m: 8, heading_deg: 10, layout: three_marker}
    - {x_m: -6, y_m: 8, heading_deg: 47, layout: three_marker}
    - {x_m: 4, y_m: 8, heading_deg: 84, layout: three_marker}
    - {x_m: 14, y_m: 8, heading_deg: 121, layout: three_marker}
    - {x_m: 24, y_m: 8, heading_deg: 158, layout: three_marker}
    - {x_m: -16, y_m: 18, heading_deg: 195, layout: three_marker}
    - {x_m: -6, y_m: 18, heading_deg: 232, layout: three_marker}
    - {x_m: 4, y_m: 18, heading_deg: 269, layout: three_marker}
    - {x_m: 14, y_m: 18, heading_deg: 306, layout: three_marker}
    - {x_m: 24, y_m: 18, heading_deg: 343, layout: three_marker}
radio: {model: ideal}
outputs: {trajectory_rate_hz: 1}
modules:
  - module: landing
    params: {strategy: adaptive, altitude_m: 10}
