# swarmsim: the command line, launcher and co-simulation coordinator.
# swarmsim_cli: the scenario catalogue (every section and module), the sections the
# command line itself owns, and the run: its plan, supervision, coordinator loop,
# outputs, summary and progress. src/main.cc only parses the command line.
swarmsim_add_library(cli
  SOURCES src/catalogue.cc src/outputs_section.cc src/python_module.cc
          src/run_plan.cc src/host.cc src/launcher.cc src/run_loop.cc src/run_outputs.cc
          src/run_summary.cc src/run_health.cc src/progress.cc
          src/run_command.cc src/validate_command.cc src/python_command.cc
  DEPS swarmsim::scenario swarmsim::world swarmsim::formation swarmsim::simulation_sections
       swarmsim::heartbeat_descriptor swarmsim::landing_descriptor
       swarmsim::muscop_descriptor swarmsim::reconfig_descriptor swarmsim::takeoff_descriptor
       swarmsim::cosim)
swarmsim_add_program(swarmsim SOURCES src/main.cc DEPS swarmsim::cli CLI11::CLI11)

foreach(t catalogue run_plan launcher run_outputs run_summary run_health progress)
  swarmsim_add_test(cli_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::cli)
endforeach()
