# Scenario A without the adjustment (thesis Table 7.4, left column): the same 3238 m
# at 10 m/s on go-to legs at one altitude, 20 m above the highest ground of the path
# (209.0 m), so that only the altitude changes differ from rural_tf.yaml.
name: terrain_rural_flat
seed: 1
duration_s: 1200
cosim: {timeout_s: 60}
uavs: {count: 1, layout: linear, spacing_m: 20, heading_deg: 90, center_m: [50, 0, 0]}
world: {dem: dems/rural-hills.asc}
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
      speed_mps: 10
      waypoints:  # up_m: absolute (ENU z)
        - {east_m: 50, north_m: 0, up_m: 229}
        - {east_m: 3288, north_m: 0, up_m: 229}
