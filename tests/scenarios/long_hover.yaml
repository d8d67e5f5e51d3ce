# 4 UAVs hover for a long time: a run that is still going when a test interferes.
name: long_hover
seed: 3
duration_s: 3600
cosim: {timeout_s: 2}
uavs: {count: 4}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 5, hover_s: 3000}
