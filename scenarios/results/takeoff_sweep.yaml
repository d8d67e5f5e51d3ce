# Figs. 5.17–5.19: take-off time of sequential, fast-sequential and
# semi-simultaneous procedures for 10–50 UAVs in matrix, circle and linear
# formations. One co-simulation per point (engine + netsim ardusim_80211a +
# the take-off agents); 45 runs.
#   build/bin/swarmsim sweep scenarios/results/takeoff_sweep.yaml
base: takeoff_base.yaml
out: runs/results/takeoff_sweep
grid:
  modules.0.params.air_shape: [matrix, circle, linear]
  modules.0.params.procedure: [sequential, fast_sequential, semi_simultaneous]
  uavs.count: [10, 20, 30, 40, 50]
seeds: [1]
workers: 2
timeout_s: 1800
