# MUSCOP with the resilience mechanism (thesis ch. 6): missions, liveness, agents, main.
swarmsim_add_library(muscop SOURCES src/mission.cc src/liveness.cc DEPS swarmsim::core)
swarmsim_add_test(muscop_mission_test SOURCES test/mission_test.cc DEPS swarmsim::muscop)
swarmsim_add_test(muscop_liveness_test SOURCES test/liveness_test.cc DEPS swarmsim::muscop)

# The distributed agents and their participant process.
swarmsim_add_library(muscop_agent
  SOURCES main/muscop_messages.cc main/muscop_agent.cc main/terrain_flight.cc
  DEPS swarmsim::muscop swarmsim::agent swarmsim::terrain_following swarmsim::world)
target_include_directories(swarmsim_muscop_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/main)
swarmsim_add_executable(swarmsim-muscop SOURCES main/main.cc DEPS swarmsim::muscop_agent swarmsim::participant_main)

# The `module: muscop` descriptor (parameters, checks, bus commands), for the scenario catalogue.
swarmsim_add_library(muscop_descriptor SOURCES src/descriptor.cc DEPS swarmsim::scenario)
