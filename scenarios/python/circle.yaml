# A Python agent (circle.py, next to this file) flies every UAV once around a circle
# of 8 m at 4 m/s and lands it where it took off (docs/tutorials/python-agent.md).
#   swarmsim run scenarios/python/circle.yaml
name: python_circle
seed: 1
duration_s: 60
uavs: {count: 3, layout: linear, spacing_m: 30}
radio: {model: ideal}
modules:
  - module: python
    name: circle
    params:
      script: circle.py
      args: {altitude_m: 10, radius_m: 8, speed_mps: 4, laps: 1}
outputs: {trajectory_rate_hz: 5}
