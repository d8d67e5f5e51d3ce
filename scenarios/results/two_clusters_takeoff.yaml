# The thesis's irregular ground of Fig. 4.11 / Table 4.2 flown in the
# co-simulation: 25 UAVs in two clusters on the ground (20 + 5, 50 m apart
# inside, centres 500 m apart), a 20 m matrix at 30 m half-way between them,
# semi-simultaneous take-off (KMA, ED-CST, best batching).
#   tests/netns-exec.sh build/bin/swarmsim run scenarios/results/two_clusters_takeoff.yaml --out runs/two_clusters
name: two_clusters_takeoff
seed: 1
duration_s: 900
cosim: {end_when_done: true}
uavs:
  count: 25
  layout: two_clusters
  spacing_m: 50
  clusters: {small_count: 5, shape: matrix, separation_m: 500}
engine:
  near_miss_m: 8
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
modules:
  - module: takeoff
    params: {air_shape: matrix, air_spacing_m: 20, altitude_m: 30, procedure: semi_simultaneous}
outputs: {trajectory_rate_hz: 2}
