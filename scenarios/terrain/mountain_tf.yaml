# Thesis §7.3.2 scenario B (mountain, Tables 7.5-7.6, Fig. 7.14) on the synthetic
# mountain DEM (docs/terrain.md): one UAV flies the 6193 m mission 20 m above the
# ground with terrain following, look-ahead 4 m (the thesis's best for this scenario),
# at the thesis's mission speed of 12.2 m/s (its Table 7.6 flies the 6193 m in 507 s
# without the adjustment; max_v_hor = 15 m/s is the cap, docs/results-ch7.md).
# DEM: bench/terrain/results.py dems (or build/bin/swarmsim-dem mountain -o
# scenarios/terrain/dems/mountain.asc).
name: terrain_mountain_tf
seed: 1
duration_s: 2400
cosim: {timeout_s: 60}
uavs: {count: 1, layout: linear, spacing_m: 20, heading_deg: 90, center_m: [50, 0, 0]}
world: {dem: dems/mountain.asc}
engine:
  climb_mps: 5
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
        - {east_m: 6243, north_m: 0, up_m: 20}
      terrain_following: {enabled: true, max_horizontal_mps: 12.2, look_ahead_m: 4}
