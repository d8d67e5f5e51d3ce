# The quick-start module: take off, exchange heartbeats, land.
# The `module: heartbeat` descriptor and its parameter table, for the scenario catalogue.
swarmsim_add_library(heartbeat_descriptor
  SOURCES src/descriptor.cc src/heartbeat_params.cc
  DEPS swarmsim::scenario)
# The agents and their host (MakeHost).
swarmsim_add_library(heartbeat
  SOURCES src/heartbeat_agent.cc src/host.cc
  DEPS swarmsim::heartbeat_descriptor swarmsim::agent)
swarmsim_add_executable(swarmsim-heartbeat
  SOURCES src/main.cc
  DEPS swarmsim::heartbeat swarmsim::module_main)
swarmsim_add_test(heartbeat_agent_test
  SOURCES test/heartbeat_agent_test.cc
  DEPS swarmsim::heartbeat swarmsim::test_bed)
