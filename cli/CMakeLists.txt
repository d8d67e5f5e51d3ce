# swarmsim: the command line, launcher and co-simulation coordinator.
swarmsim_add_executable(swarmsim
  SOURCES src/main.cc src/run_command.cc src/launcher.cc src/run_outputs.cc src/run_summary.cc src/progress.cc
  DEPS swarmsim::cosim swarmsim::scenario CLI11::CLI11)
