# The control run with its mission read from a QGroundControl file (QGC WPL 110):
# take-off, the 4 thesis waypoints as NAV_WAYPOINT items, RTL (= land at the last).
name: muscop_qgc_control
seed: 7
duration_s: 300
cosim: {timeout_s: 30}  # patient with a loaded shared machine; results do not depend on it
uavs: {count: 4, layout: line, spacing_m: 50}
engine:
  sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: 0.05}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 2}
modules:
  - module: muscop
    params: {start: ground, speed_mps: 10, mission_file: thesis_mission.waypoints}
