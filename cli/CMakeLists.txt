# swarmsim: the command line, launcher and co-simulation coordinator.
# swarmsim_cli: the scenario catalogue (every section and module) and the
# sections the command line itself owns.
swarmsim_add_library(cli
  SOURCES src/catalogue.cc src/outputs_section.cc src/python_module.cc
  DEPS swarmsim::scenario swarmsim::simulation_sections swarmsim::heartbeat_descriptor swarmsim::landing_descriptor
       swarmsim::muscop_descriptor swarmsim::reconfig_descriptor swarmsim::takeoff_descriptor)
swarmsim_add_executable(swarmsim
  SOURCES src/main.cc src/run_command.cc src/launcher.cc src/run_outputs.cc src/run_summary.cc src/progress.cc
  DEPS swarmsim::cli swarmsim::cosim CLI11::CLI11)
swarmsim_add_test(cli_catalogue_test SOURCES test/catalogue_test.cc DEPS swarmsim::cli)
