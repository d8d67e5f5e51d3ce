# Terrain following in a MUSCOP mission (thesis §7.2) on a 600 m stretch of the
# synthetic rural DEM, next to this file when it runs (tests/integration/terrain_test.cc
# writes it: swarmsim-dem rural-hills --x-min 1300 --x-max 2000 --y-min -60 --y-max 60).
# The ground rises ~50 m; 2 UAVs side by side, 20 m apart, hold 20 m above it.
name: terrain_rural_tf
seed: 3
duration_s: 300
cosim: {timeout_s: 30}
uavs: {count: 2, layout: linear, spacing_m: 20, heading_deg: 90, center_m: [1350, 0, 0]}
world: {dem: terrain_rural_window.asc}
engine:
  climb_mps: 5    # the follower commands up to 5 m/s (thesis max_v_ver)
  descent_mps: 5
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ideal}
outputs: {trajectory_rate_hz: 5}
modules:
  - module: muscop
    params:
      start: ground
      waypoints:  # up_m: above the ground
        - {east_m: 1350, north_m: 0, up_m: 20}
        - {east_m: 1950, north_m: 0, up_m: 20}
      terrain_following: {enabled: true, look_ahead_m: 8}
