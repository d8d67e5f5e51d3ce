# 3 UAVs climb 2 m, exchange heartbeats for 1 s and land: a run of ~4 s simulated.
name: heartbeat_tiny
seed: 1
duration_s: 20
uavs: {count: 3, spacing_m: 5}
radio: {model: ideal, ideal: {latency_ms: 1}}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 2, period_ms: 100, hover_s: 1}
outputs: {trajectory_rate_hz: 5}
