# The quick-start module: take off, exchange heartbeats, land.
swarmsim_add_library(heartbeat
  SOURCES src/heartbeat_agent.cc
  DEPS swarmsim::agent)
swarmsim_add_executable(swarmsim-heartbeat
  SOURCES src/main.cc
  DEPS swarmsim::heartbeat swarmsim::participant_main)

# The `module: heartbeat` descriptor (parameters, checks, bus commands), for the scenario catalogue.
swarmsim_add_library(heartbeat_descriptor SOURCES src/descriptor.cc DEPS swarmsim::scenario)
