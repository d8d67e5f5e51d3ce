seed: 7
radio:
  model: dcf_80211
  dcf: {rate_mbps: 7}
