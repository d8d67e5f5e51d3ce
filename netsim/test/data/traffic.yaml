# Standalone example: 4 UAVs, everybody broadcasting 100 B at 5 Hz.
seed: 7
duration_s: 2
window_ms: 10
radio:
  model: dcf_80211
  dcf: {standard: 80211a, rate_mbps: 6}
  propagation: {model: log_distance, exponent: 3}
traffic:
  - nodes: all
    bytes: 100
    rate_hz: 5
  - nodes: [0]
    bytes: 500
    rate_hz: 20
    start_s: 0.5
