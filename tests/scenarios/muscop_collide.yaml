# Two UAVs sent to the same point (integration tests): MUSCOP lands the slave on its
# master's position (landing_scale 0 and no landing spacing), so it comes down on the
# master, which landed there first.
name: muscop_collide
seed: 7
duration_s: 40
uavs: {count: 2, layout: line, spacing_m: 10}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ideal}
outputs: {trajectory_rate_hz: 1}
modules:
  - module: muscop
    params:
      start: ground
      waypoints: [{east_m: 0, north_m: 0, up_m: 10}]
      landing_scale: 0
      landing_spacing_m: 0
