# The agent host: one agent per UAV inside a module's participant process.
swarmsim_add_library(agent
  SOURCES src/agent_host.cc
  DEPS swarmsim::cosim)
swarmsim_add_test(agent_host_test
  SOURCES test/agent_host_test.cc
  DEPS swarmsim::agent)
