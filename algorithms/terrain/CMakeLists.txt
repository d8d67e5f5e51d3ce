# terrain: per-UAV terrain following (thesis §7.2): the PD controller on the vertical
# speed, the horizontal velocity toward the waypoint, the DEM look-ahead reference.
swarmsim_add_library(terrain_following SOURCES src/follower.cc DEPS swarmsim::world)
# The tuning experiment (step response) closed around the real engine.
swarmsim_add_library(terrain_tuning SOURCES src/step_response.cc
                     DEPS swarmsim::terrain_following swarmsim::engine)
swarmsim_add_test(terrain_follower_test SOURCES test/follower_test.cc DEPS swarmsim::terrain_following)
swarmsim_add_test(terrain_step_response_test SOURCES test/step_response_test.cc
                  DEPS swarmsim::terrain_tuning)
