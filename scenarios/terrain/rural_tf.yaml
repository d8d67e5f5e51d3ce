# Thesis §7.3.2 scenario A (rural hills, Tables 7.3-7.4, Fig. 7.13) on the synthetic
# rural DEM (docs/terrain.md): one UAV flies the 3238 m mission 20 m above the ground
# with terrain following, look-ahead 8 m (the thesis's best for this scenario), at the
# thesis's mission speed of 10 m/s (its Table 7.4 flies the 3238 m in 324 s without the
# adjustment; max_v_hor = 15 m/s is the cap, docs/results-ch7.md).
# The DEM is generated, not shipped: bench/terrain/results.py dems (or
# build/bin/swarmsim-dem rural-hills -o scenarios/terrain/dems/rural-hills.asc).
name: terrain_rural_tf
seed: 1
duration_s: 1200
cosim: {timeout_s: 60}
uavs: {count: 1, layout: linear, spacing_m: 20, heading_deg: 90, center_m: [50, 0, 0]}
world: {dem: dems/rural-hills.asc}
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
        - {east_m: 50, north_m: 0, up_m: 20}
        - {east_m: 3288, north_m: 0, up_m: 20}
      terrain_following: {enabled: true, max_horizontal_mps: 10, look_ahead_m: 8}
