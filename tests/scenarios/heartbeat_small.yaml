# 10 UAVs take off, exchange heartbeats for 20 s over 802.11a and land (integration tests).
name: heartbeat_small
seed: 7
duration_s: 90
uavs: {count: 10, layout: grid, spacing_m: 10}
radio: {model: dcf_80211}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 10, period_ms: 100, hover_s: 20}
outputs: {trajectory_rate_hz: 10, lcm_log: true}
