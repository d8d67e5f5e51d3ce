# One UAV takes off 14 m from the pad, climbs to 20 m, flies to the pad's
# surveyed coordinates on its GNSS estimate and lands there with the
# autopilot's `land` alone (thesis section 8.2, first set of experiments: the
# reference), in 3 m/s wind with gusts. docs/results-landing.md.
name: landing_gps
seed: 1
duration_s: 300
cosim: {timeout_s: 60}  # 300 KB camera frames on a loaded machine
uavs: {count: 1, layout: grid, center_m: [-10, -10, 0]}
engine:
  # GNSS: 0.68 m per axis makes the GPS landing's mean error the thesis's
  # measured 0.85 m (Rayleigh mean 1.25 sigma); docs/results-landing.md.
  sensors: {gnss_sigma_horizontal_m: 0.68, baro_sigma_m: 0.1}
  wind: {speed_mps: 3.0, from_deg: 40}
world:
  pads: [{x_m: 0, y_m: 0, heading_deg: 17, layout: three_marker}]
radio: {model: ideal}
outputs: {trajectory_rate_hz: 10}
modules:
  - module: landing
    params: {strategy: gps}
