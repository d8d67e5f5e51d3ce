# 100 UAVs take off and exchange heartbeats over a radio where everyone hears everyone
# (integration tests): the swarm state, the events and the radio receptions of a step
# are each larger than 16 KiB, a quarter of the smallest shared-memory ring.
name: heartbeat_100_ideal
seed: 7
duration_s: 4
uavs: {count: 100, layout: grid, spacing_m: 10}
radio: {model: ideal}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 10, period_ms: 100, hover_s: 1}
outputs: {trajectory_rate_hz: 10, lcm_log: true}
