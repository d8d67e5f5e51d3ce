# Terrain following in a MUSCOP mission (thesis §7.2): scenario A, the full 3238 m
# mission over the synthetic rural DEM, next to this file when it runs
# (tests/integration/terrain_test.cc writes it: swarmsim-dem rural-hills --y-min -60
# --y-max 60). 2 UAVs side by side, 20 m apart, hold 20 m above the ground at the
# thesis's mission speed of 10 m/s (scenarios/terrain/rural_tf.yaml, docs/results-ch7.md).
name: terrain_rural_tf
seed: 3
duration_s: 600
cosim: {timeout_s: 30}
uavs: {count: 2, layout: linear, spacing_m: 20, heading_deg: 90, center_m: [50, 0, 0]}
world: {dem: terrain_rural_window.asc}
engine:
  climb_mps: 5    # the follower commands up to 5 m/s (thesis max_v_ver)
  descent_mps: 5
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ideal}
outputs: {trajectory_rate_hz: 100}  # every step: the stop time to 0.1 s
modules:
  - module: muscop
    params:
      start: ground
      waypoints:  # up_m: above the ground
        - {east_m: 50, north_m: 0, up_m: 20}
        - {east_m: 3288, north_m: 0, up_m: 20}
      terrain_following: {enabled: true, max_horizontal_mps: 10, look_ahead_m: 8}
