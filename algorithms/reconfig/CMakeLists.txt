# Mid-air reconfiguration (thesis §7.1): sectors, layers, approaches A-D, encounters.
swarmsim_add_library(reconfig SOURCES src/sectors.cc src/plan.cc src/encounters.cc src/min_sectors.cc
                     DEPS swarmsim::assignment swarmsim::geometry)
swarmsim_add_test(reconfig_sectors_test SOURCES test/sectors_test.cc DEPS swarmsim::reconfig)
swarmsim_add_test(reconfig_plan_test SOURCES test/plan_test.cc DEPS swarmsim::reconfig swarmsim::formation)
swarmsim_add_test(reconfig_encounters_test SOURCES test/encounters_test.cc DEPS swarmsim::reconfig)

# The distributed reconfiguration agents and their participant process.
swarmsim_add_library(reconfig_agent
  SOURCES main/reconfig_messages.cc main/reconfig_agent.cc
  DEPS swarmsim::reconfig swarmsim::formation swarmsim::agent)
target_include_directories(swarmsim_reconfig_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/main)
swarmsim_add_executable(swarmsim-reconfig SOURCES main/main.cc DEPS swarmsim::reconfig_agent swarmsim::participant_main)
swarmsim_add_test(reconfig_messages_test SOURCES test/messages_test.cc DEPS swarmsim::reconfig_agent)
swarmsim_add_test(reconfig_thesis_results_test SOURCES test/thesis_results_test.cc
                  DEPS swarmsim::reconfig swarmsim::formation)

# The `module: reconfig` descriptor (parameters, checks, bus commands), for the scenario catalogue.
swarmsim_add_library(reconfig_descriptor SOURCES src/descriptor.cc DEPS swarmsim::scenario)
