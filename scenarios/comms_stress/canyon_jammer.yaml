# Comms stress in a street canyon: 30 UAVs hover 10 m up in a 20 m wide street lined
# with 12-24 m buildings (canyon_buildings.geojson, local metres) and broadcast 64 B
# heartbeats at 5 Hz over 802.11a (dcf_80211, log-distance loss, building obstruction)
# while a jammer at the street's north end, pulsed 50 % of each 100 ms, switches on at
# 8 s. `jammer_sweep.yaml` sweeps its power over seeds (docs/tutorials/comms-stress.md).
name: canyon_jammer
seed: 1
duration_s: 30
uavs: {count: 30, layout: linear, spacing_m: 6, heading_deg: 90, center_m: [0, -20, 0]}
world: {buildings: canyon_buildings.geojson}
radio:
  model: dcf_80211
  jammers:
    - {x_m: 0, y_m: 110, z_m: 10, tx_power_dbm: 10, duty_cycle: 0.5, period_ms: 100, start_s: 8}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 10, period_ms: 200, hover_s: 15}
outputs: {trajectory_rate_hz: 2}
