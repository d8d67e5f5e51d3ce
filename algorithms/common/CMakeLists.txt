# The agent host: one agent per UAV inside a module's participant process, and the
# module host every module's MakeHost builds (module_host.h).
swarmsim_add_library(agent
  SOURCES src/agent_host.cc src/module_host.cc
  DEPS swarmsim::cosim swarmsim::scenario swarmsim::core)
swarmsim_add_test(agent_host_test
  SOURCES test/agent_host_test.cc
  DEPS swarmsim::agent)

# The main() of every module program (agent::ModuleMain).
swarmsim_add_library(module_main
  SOURCES src/module_main.cc
  DEPS swarmsim::agent swarmsim::participant_main)

# The scenario sections every run of agents needs (run, cosim, origin, uavs, world,
# engine, radio, faults): the command line's catalogue and the test bed start from them.
swarmsim_add_library(simulation_sections
  SOURCES src/simulation_sections.cc
  DEPS swarmsim::scenario swarmsim::world swarmsim::formation swarmsim::engine_section
       swarmsim::netsim_section)

# The in-process test bed: agents, engine and channel over the in-memory bus.
swarmsim_add_library(test_bed
  SOURCES src/test_bed.cc
  DEPS swarmsim::agent swarmsim::simulation_sections swarmsim::engine_participant
       swarmsim::netsim_participant)
swarmsim_add_test(test_bed_test
  SOURCES test/test_bed_test.cc
  DEPS swarmsim::test_bed)
