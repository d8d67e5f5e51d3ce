# Quick start: 10 UAVs take off, exchange heartbeats over the radio, and land.
# Run it with `make run`, or `build/bin/swarmsim run scenarios/quickstart.yaml`.
name: quickstart
seed: 42
duration_s: 90
uavs:
  count: 10
  layout: grid
  spacing_m: 10
radio:
  model: ideal
  latency_ms: 1
modules:
  - module: heartbeat
    params:
      takeoff_altitude_m: 20
      period_ms: 200
      hover_s: 45
outputs:
  trajectory_rate_hz: 10
