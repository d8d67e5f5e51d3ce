# MUSCOP with the resilience mechanism (thesis ch. 6): missions, liveness, agents, main.
swarmsim_add_library(muscop SOURCES src/mission.cc src/liveness.cc DEPS swarmsim::core)
swarmsim_add_test(muscop_mission_test SOURCES test/mission_test.cc DEPS swarmsim::muscop)
swarmsim_add_test(muscop_liveness_test SOURCES test/liveness_test.cc DEPS swarmsim::muscop)
swarmsim_add_test(muscop_position_book_test SOURCES test/position_book_test.cc DEPS swarmsim::muscop)

# The `module: muscop` descriptor and its parameter table, for the scenario catalogue; the
# distributed agents, their messages, the terrain flight and their host (MakeHost); the program.
swarmsim_add_module(muscop
  DESCRIPTOR src/descriptor.cc src/muscop_params.cc src/mission_source.cc
  DESCRIPTOR_DEPS swarmsim::muscop swarmsim::terrain_following swarmsim::world
                  swarmsim::engine_section
  AGENT src/muscop_messages.cc src/muscop_agent.cc src/terrain_flight.cc src/host.cc)
swarmsim_add_test(muscop_params_test SOURCES test/muscop_params_test.cc
                  DEPS swarmsim::muscop_descriptor)
swarmsim_add_test(muscop_agent_test SOURCES test/muscop_agent_test.cc
                  DEPS swarmsim::muscop_agent swarmsim::test_bed)
# A QGC waypoint and a GeoJSON building at one latitude and longitude share their x, y.
swarmsim_add_test(muscop_wgs84_inputs_test SOURCES test/wgs84_inputs_test.cc
                  DEPS swarmsim::muscop_agent swarmsim::world)
