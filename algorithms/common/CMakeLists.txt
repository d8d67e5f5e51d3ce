# The agent host: one agent per UAV inside a module's participant process.
swarmsim_add_library(agent
  SOURCES src/agent_host.cc
  DEPS swarmsim::cosim)
