# swarmsim: the command line, launcher and co-simulation coordinator.
# swarmsim_cli_catalogue: the scenario catalogue (every section and module) and the sections
# the command line itself owns. swarmsim_cli: the run: its plan, supervision, coordinator loop,
# outputs, summary and progress; the check against a baseline file: the file and its
# tolerances, a run's metrics, the comparison and its statistics, the JUnit report.
# src/main.cc only parses the command line.
swarmsim_add_library(cli_catalogue
  SOURCES src/catalogue.cc src/outputs_section.cc src/python_module.cc
  DEPS swarmsim::scenario swarmsim::simulation_sections
       swarmsim::heartbeat_descriptor swarmsim::landing_descriptor
       swarmsim::muscop_descriptor swarmsim::reconfig_descriptor swarmsim::takeoff_descriptor)
swarmsim_add_library(cli
  SOURCES src/run_plan.cc src/host.cc src/launcher.cc src/run_loop.cc src/run_outputs.cc
          src/run_summary.cc src/run_lock.cc src/run_health.cc src/progress.cc
          src/tolerance.cc src/run_metrics.cc src/baseline_file.cc src/sample_statistics.cc
          src/metric_comparison.cc src/junit_report.cc
          src/run_command.cc src/validate_command.cc src/python_command.cc src/check_command.cc
  DEPS swarmsim::cli_catalogue swarmsim::world swarmsim::formation swarmsim::cosim Boost::headers)
swarmsim_add_program(swarmsim SOURCES src/main.cc DEPS swarmsim::cli CLI11::CLI11)

foreach(t catalogue run_plan launcher run_outputs run_summary run_lock run_health progress
          tolerance run_metrics baseline_file sample_statistics metric_comparison junit_report)
  swarmsim_add_test(cli_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::cli)
endforeach()
# The JUnit report validates against the schema CI services read (xmllint).
if(TARGET cli_junit_report_test)
  target_compile_definitions(cli_junit_report_test PRIVATE SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
