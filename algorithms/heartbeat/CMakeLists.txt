# The quick-start module: take off, exchange heartbeats, land. Its descriptor and
# parameter table; its agents and their host (MakeHost); its program.
swarmsim_add_module(heartbeat
  DESCRIPTOR src/descriptor.cc src/heartbeat_params.cc
  AGENT src/heartbeat_agent.cc src/host.cc)
swarmsim_add_test(heartbeat_agent_test
  SOURCES test/heartbeat_agent_test.cc
  DEPS swarmsim::heartbeat_agent swarmsim::test_bed)
