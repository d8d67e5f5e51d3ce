duration_s: soon
cosim:
  step_ms: 0
modules:
  - module: heartbeat
    params:
      period_ms: -5
