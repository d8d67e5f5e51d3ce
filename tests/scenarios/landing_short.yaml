# Vision landing through real processes, kept short for make test: one UAV
# 3.6 m from a three-marker pad climbs to 12 m, flies to the pad's surveyed
# coordinates on its GNSS estimate and lands, in 3 m/s wind with gusts, the
# GNSS error of scenarios/landing/ (0.68 m per axis), camera at 5 Hz.
# The integration test sets modules[0].params.strategy and the seed.
name: landing_short
seed: 1
duration_s: 200
cosim: {timeout_s: 60}
uavs: {count: 1, layout: grid, center_m: [-3, -2, 0]}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.68, baro_sigma_m: 0.1}
  wind: {speed_mps: 3.0, from_deg: 40}
  camera: {enabled: true, rate_hz: 5}
world:
  pads: [{x_m: 0, y_m: 0, heading_deg: 17, layout: three_marker}]
radio: {model: ideal}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: landing
    params: {strategy: adaptive, altitude_m: 12}
