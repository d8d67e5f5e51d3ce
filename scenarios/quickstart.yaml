# Quick start: 10 UAVs take off, exchange heartbeats over the radio, and land.
# Run it with `make run`, or `build/bin/swarmsim run scenarios/quickstart.yaml`.
name: quickstart
seed: 42
duration_s: 120
uavs:
  count: 10
  layout: grid
  spacing_m: 10
radio:
  model: dcf_80211        # 802.11a broadcast, 6 Mb/s, log-distance path loss
modules:
  - module: heartbeat
    params:
      takeoff_altitude_m: 20
      period_ms: 200
      hover_s: 30
outputs:
  trajectory_rate_hz: 10
