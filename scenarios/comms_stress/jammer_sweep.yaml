# The canyon's heartbeat delivery against the jammer's power, over seeds:
#   swarmsim sweep scenarios/comms_stress/jammer_sweep.yaml
#   swarmsim plot runs/jammer_sweep --x tx_power_dbm --y heartbeat.delivery_ratio
base: canyon_jammer.yaml
grid:
  radio.jammers.0.tx_power_dbm: [0, 10, 20, 30]
seeds: {from: 1, count: 2}
