# 25 UAVs on a 10 m ground grid take off semi-simultaneously into a 20 m
# matrix at 30 m, over the thesis's 802.11a loss model (integration test).
# GNSS errors are RTK-sized so that "within 1 m of the slot" is a fair test
# of the protocol and the autopilot, not of the GNSS.
name: takeoff_25
seed: 11
duration_s: 400
uavs: {count: 25, layout: grid, spacing_m: 10}
engine:
  near_miss_m: 8          # report any pair closer than the safety distance
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
modules:
  - module: takeoff
    params: {air_shape: matrix, air_spacing_m: 20, altitude_m: 30, procedure: semi_simultaneous, safety_m: 8}
outputs: {trajectory_rate_hz: 2}
