# MUSCOP with the resilience mechanism (thesis ch. 6): missions, liveness, agents, main.
swarmsim_add_library(muscop SOURCES src/mission.cc src/liveness.cc DEPS swarmsim::core)
swarmsim_add_test(muscop_mission_test SOURCES test/mission_test.cc DEPS swarmsim::muscop)
swarmsim_add_test(muscop_liveness_test SOURCES test/liveness_test.cc DEPS swarmsim::muscop)

# The `module: muscop` descriptor and its parameter table, for the scenario catalogue.
swarmsim_add_library(muscop_descriptor
  SOURCES src/descriptor.cc src/muscop_params.cc
  DEPS swarmsim::scenario swarmsim::muscop swarmsim::terrain_following swarmsim::world)

# The distributed agents, their messages, the terrain flight and their host (MakeHost).
swarmsim_add_library(muscop_agent
  SOURCES src/muscop_messages.cc src/muscop_agent.cc src/terrain_flight.cc src/host.cc
  DEPS swarmsim::muscop_descriptor swarmsim::muscop swarmsim::agent swarmsim::terrain_following
       swarmsim::world)
swarmsim_add_executable(swarmsim-muscop SOURCES src/main.cc
                        DEPS swarmsim::muscop_agent swarmsim::module_main)
swarmsim_add_test(muscop_agent_test SOURCES test/muscop_agent_test.cc
                  DEPS swarmsim::muscop_agent swarmsim::test_bed)
# A QGC waypoint and a GeoJSON building at one latitude and longitude share their x, y.
swarmsim_add_test(muscop_wgs84_inputs_test SOURCES test/wgs84_inputs_test.cc
                  DEPS swarmsim::muscop_agent swarmsim::world)
