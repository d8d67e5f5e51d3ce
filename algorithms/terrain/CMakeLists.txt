# terrain: per-UAV terrain following (thesis §7.2): the PD controller on the vertical
# speed, the horizontal velocity toward the waypoint, the DEM look-ahead reference.
swarmsim_add_library(terrain_following SOURCES src/follower.cc DEPS swarmsim::dem)
# Closed loop against the real engine (ODE physics and autopilot): the step response.
swarmsim_add_test(terrain_follower_test SOURCES test/follower_test.cc
                  DEPS swarmsim::terrain_following swarmsim::engine)
