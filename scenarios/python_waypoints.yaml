# A waypoint mission written in Python (bindings/python/examples/waypoints.py):
# 4 UAVs take off, fly a 20 m square in formation, waiting for each other at
# every corner over the radio, and land. The Python module runs next to the
# C++ engine and netsim, in the same lockstep.
#   build/bin/swarmsim run scenarios/python_waypoints.yaml
name: python_waypoints
seed: 11
duration_s: 120
uavs: {count: 4, layout: grid, spacing_m: 5}
radio: {model: ideal, ideal: {latency_ms: 1}}
engine:
  # RTK-sized GNSS errors: the example checks the formation to 1.5 m.
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
modules:
  - module: python
    name: waypoints
    params:
      script: ../bindings/python/examples/waypoints.py
      args: {altitude_m: 10, side_m: 20, speed_mps: 8, period_ms: 200}
outputs: {trajectory_rate_hz: 10}
