# Mid-air reconfiguration (thesis §7.1): sectors, layers, approaches A-D, encounters.
swarmsim_add_library(reconfig SOURCES src/sectors.cc src/plan.cc src/encounters.cc src/min_sectors.cc
                     DEPS swarmsim::assignment swarmsim::geometry)
swarmsim_add_test(reconfig_sectors_test SOURCES test/sectors_test.cc DEPS swarmsim::reconfig)
swarmsim_add_test(reconfig_plan_test SOURCES test/plan_test.cc DEPS swarmsim::reconfig swarmsim::formation)
swarmsim_add_test(reconfig_encounters_test SOURCES test/encounters_test.cc DEPS swarmsim::reconfig)
swarmsim_add_test(reconfig_thesis_results_test SOURCES test/thesis_results_test.cc
                  DEPS swarmsim::reconfig swarmsim::formation)

# The `module: reconfig` descriptor and its parameter table, for the scenario catalogue; the
# distributed reconfiguration agents, their messages and their host (MakeHost); the program.
swarmsim_add_module(reconfig
  DESCRIPTOR src/descriptor.cc src/reconfig_agent_params.cc
  DESCRIPTOR_DEPS swarmsim::formation swarmsim::reconfig
  AGENT src/reconfig_messages.cc src/reconfig_agent.cc src/host.cc)
swarmsim_add_test(reconfig_messages_test SOURCES test/messages_test.cc DEPS swarmsim::reconfig_agent)
swarmsim_add_test(reconfig_agent_test SOURCES test/reconfig_agent_test.cc
                  DEPS swarmsim::reconfig_agent swarmsim::takeoff_agent swarmsim::test_bed)
