name: bad
uavs:
  count: 4
  colour: red
