# One UAV takes off 14 m from the pad, climbs to 20 m, flies to the pad's
# surveyed coordinates on its GNSS estimate and lands on it with Algorithm 8.1
# (thesis section 8.2, second set of experiments), in 3 m/s wind with gusts.
# The pad carries the thesis's 56 and 18 cm markers and a 6 cm one at the
# landing point (three_marker), seen down to z1 = 0.3 m. docs/results-landing.md.
name: landing_static
seed: 1
duration_s: 300
cosim: {timeout_s: 60}  # 300 KB camera frames on a loaded machine
uavs: {count: 1, layout: grid, center_m: [-10, -10, 0]}
engine:
  # GNSS: 0.68 m per axis makes the GPS landing's mean error the thesis's
  # measured 0.85 m (Rayleigh mean 1.25 sigma); docs/results-landing.md.
  sensors: {gnss_sigma_horizontal_m: 0.68, baro_sigma_m: 0.1}
  wind: {speed_mps: 3.0, from_deg: 40}
  camera: {enabled: true, rate_hz: 5}  # 5 Hz: the cost of the 30-seed sweeps (default 15)
world:
  pads: [{x_m: 0, y_m: 0, heading_deg: 17, layout: three_marker}]
radio: {model: ideal}
outputs: {trajectory_rate_hz: 10}
modules:
  - module: landing
    params: {strategy: static, trace_frames: true}
