# Soak: one hour of sim time of a 20-UAV MUSCOP mission (60 waypoints, 500 m zig-zag
# legs at 10 m/s) over the thesis's lossy radio, with two motor failures and a UAV whose
# radio goes off for two minutes. bench/soak/run.sh runs it on a lossless bus and with 5 %
# bus loss, samples every process's memory, and checks that the outputs are identical.
# MUSCOP reports done at 924 s; cosim.end_when_done: false runs on to the full hour.
name: soak_muscop
seed: 11
duration_s: 3600
cosim: {timeout_s: 60, end_when_done: false}
uavs: {count: 20, layout: line, spacing_m: 30}
radio: {model: ardusim_80211a}
outputs: {trajectory_rate_hz: 1}
modules:
  - module: muscop
    params:
      start: ground
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 500, north_m: 250, up_m: 30}
        - {east_m: 0, north_m: 500, up_m: 30}
        - {east_m: 500, north_m: 750, up_m: 30}
        - {east_m: 0, north_m: 1000, up_m: 30}
        - {east_m: 500, north_m: 1250, up_m: 30}
        - {east_m: 0, north_m: 1500, up_m: 30}
        - {east_m: 500, north_m: 1750, up_m: 30}
        - {east_m: 0, north_m: 2000, up_m: 30}
        - {east_m: 500, north_m: 2250, up_m: 30}
        - {east_m: 0, north_m: 2500, up_m: 30}
        - {east_m: 500, north_m: 2750, up_m: 30}
        - {east_m: 0, north_m: 3000, up_m: 30}
        - {east_m: 500, north_m: 3250, up_m: 30}
        - {east_m: 0, north_m: 3500, up_m: 30}
        - {east_m: 500, north_m: 3750, up_m: 30}
        - {east_m: 0, north_m: 4000, up_m: 30}
        - {east_m: 500, north_m: 4250, up_m: 30}
        - {east_m: 0, north_m: 4500, up_m: 30}
        - {east_m: 500, north_m: 4750, up_m: 30}
        - {east_m: 0, north_m: 5000, up_m: 30}
        - {east_m: 500, north_m: 5250, up_m: 30}
        - {east_m: 0, north_m: 5500, up_m: 30}
        - {east_m: 500, north_m: 5750, up_m: 30}
        - {east_m: 0, north_m: 6000, up_m: 30}
        - {east_m: 500, north_m: 6250, up_m: 30}
        - {east_m: 0, north_m: 6500, up_m: 30}
        - {east_m: 500, north_m: 6750, up_m: 30}
        - {east_m: 0, north_m: 7000, up_m: 30}
        - {east_m: 500, north_m: 7250, up_m: 30}
        - {east_m: 0, north_m: 7500, up_m: 30}
        - {east_m: 500, north_m: 7750, up_m: 30}
        - {east_m: 0, north_m: 8000, up_m: 30}
        - {east_m: 500, north_m: 8250, up_m: 30}
        - {east_m: 0, north_m: 8500, up_m: 30}
        - {east_m: 500, north_m: 8750, up_m: 30}
        - {east_m: 0, north_m: 9000, up_m: 30}
        - {east_m: 500, north_m: 9250, up_m: 30}
        - {east_m: 0, north_m: 9500, up_m: 30}
        - {east_m: 500, north_m: 9750, up_m: 30}
        - {east_m: 0, north_m: 10000, up_m: 30}
        - {east_m: 500, north_m: 10250, up_m: 30}
        - {east_m: 0, north_m: 10500, up_m: 30}
        - {east_m: 500, north_m: 10750, up_m: 30}
        - {east_m: 0, north_m: 11000, up_m: 30}
        - {east_m: 500, north_m: 11250, up_m: 30}
        - {east_m: 0, north_m: 11500, up_m: 30}
        - {east_m: 500, north_m: 11750, up_m: 30}
        - {east_m: 0, north_m: 12000, up_m: 30}
        - {east_m: 500, north_m: 12250, up_m: 30}
        - {east_m: 0, north_m: 12500, up_m: 30}
        - {east_m: 500, north_m: 12750, up_m: 30}
        - {east_m: 0, north_m: 13000, up_m: 30}
        - {east_m: 500, north_m: 13250, up_m: 30}
        - {east_m: 0, north_m: 13500, up_m: 30}
        - {east_m: 500, north_m: 13750, up_m: 30}
        - {east_m: 0, north_m: 14000, up_m: 30}
        - {east_m: 500, north_m: 14250, up_m: 30}
        - {east_m: 0, north_m: 14500, up_m: 30}
        - {east_m: 500, north_m: 14750, up_m: 30}
faults:
  - {uav: 3, kind: motor_failure, near_waypoint_m: 0, goto_index: 6, goto_module: muscop}
  - {uav: 17, kind: motor_failure, near_waypoint_m: 0, goto_index: 30, goto_module: muscop}
  - {uav: 8, kind: radio_off, at_s: 600}
  - {uav: 8, kind: radio_on, at_s: 720}
