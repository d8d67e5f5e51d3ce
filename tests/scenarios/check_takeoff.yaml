# 5 UAVs in a line take off into a line at 20 m over 802.11a, and the run ends when the
# take-off is done (16 s simulated): the short scenario of the `swarmsim check` tests
# (tests/integration/check_test.cc, docs/tutorials/ci-regression.md). The GNSS errors
# and dcf_80211 make the protocol's timings vary from seed to seed (every UAV's
# in_slot_s by a few 10 ms); the master (the middle UAV) and the plan do not.
# altitude_m 23 instead of 20 stretches the take-off (plan.takeoff_time_s) by 10 %.
name: check_takeoff
seed: 7
duration_s: 60
uavs: {count: 5, layout: line, spacing_m: 10}
cosim: {step_ms: 20}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.3, gnss_sigma_vertical_m: 0.5, baro_sigma_m: 0.2}
radio: {model: dcf_80211}
modules:
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 15, altitude_m: 20, sa1_height_m: 5, sa2_below_slot_m: 5}
outputs: {trajectory_rate_hz: 1}
