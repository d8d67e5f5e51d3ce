# Memory against the swarm's size: MUSCOP with a ground start under the all-hearing radio
# (every UAV hears every other: the worst case), the first 5 s (discovery, setup and the
# join of every process). bench/memory/run.sh sets uavs.count.
name: muscop_memory
seed: 7
duration_s: 5
cosim: {timeout_s: 120}
uavs: {count: 300, layout: grid, spacing_m: 20}
radio: {model: ideal}
outputs: {trajectory_rate_hz: 1}
modules:
  - module: muscop
    params:
      start: ground
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 100, up_m: 30}
