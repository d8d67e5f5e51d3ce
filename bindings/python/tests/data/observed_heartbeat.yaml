# The C++ heartbeat module flies 4 UAVs; a raw Python participant watches the bus.
name: observed_heartbeat
seed: 5
duration_s: 30
uavs: {count: 4, spacing_m: 5}
radio: {model: ideal, ideal: {latency_ms: 1}}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 3, period_ms: 100, hover_s: 3}
  - module: python
    name: observer
    params: {script: observer.py}
outputs: {trajectory_rate_hz: 10}
