# Scenario A flown by a MUSCOP swarm: 3 UAVs side by side 40 m apart (north-south),
# each following the ground under itself, look-ahead 8 m, at 10 m/s as rural_tf.yaml.
name: terrain_rural_swarm_tf
seed: 1
duration_s: 1200
cosim: {timeout_s: 60}
uavs: {count: 3, layout: linear, spacing_m: 40, heading_deg: 90, center_m: [50, 0, 0]}
world: {dem: dems/rural-hills.asc}
engine:
  climb_mps: 5
  descent_mps: 5
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 5}
modules:
  - module: muscop
    params:
      start: ground
      waypoints:  # up_m: above the ground
        - {east_m: 50, north_m: 0, up_m: 20}
        - {east_m: 1700, north_m: 0, up_m: 20}
        - {east_m: 3288, north_m: 0, up_m: 20}
      terrain_following: {enabled: true, max_horizontal_mps: 10, look_ahead_m: 8}
