# Base of the take-off time experiments (thesis §5.2, Figs. 5.17–5.19):
# UAVs placed randomly on the ground at least 10 m apart, air formation 20 m
# apart at 30 m above the ground centroid, safety distance 8 m, KMA
# assignment, over the thesis's 802.11a model. takeoff_sweep.yaml varies the
# formation, the procedure and the swarm size. GNSS errors are RTK-sized (as
# in tests/scenarios/takeoff_25.yaml): the thesis's ArduSim flies on exact
# positions, and with a 1.5 m GNSS error UAVs 10 m apart on the ground can
# come closer than 8 m before they move.
name: takeoff_base
seed: 1
duration_s: 5400           # long enough for 50 UAVs in sequence; the run ends when the take-off does
cosim: {end_when_done: true, timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 25, layout: random, spacing_m: 10}
engine:
  near_miss_m: 8           # count pairs closer than the safety distance
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
modules:
  - module: takeoff
    params:
      air_shape: matrix
      air_spacing_m: 20
      altitude_m: 30
      assignment: kuhn_munkres
      procedure: semi_simultaneous
      detector: ed_cst
      batching: best
      safety_m: 8
outputs: {trajectory_rate_hz: 0}
