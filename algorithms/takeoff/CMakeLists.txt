swarmsim_add_library(takeoff SOURCES src/flight_path.cc src/conflicts.cc src/csth.cc src/batches.cc
                     src/plan.cc DEPS swarmsim::geometry)
# CSTH's point-to-points loop is the hot loop: let it vectorise.
set_source_files_properties(src/csth.cc PROPERTIES COMPILE_OPTIONS
                            "$<$<NOT:$<CONFIG:Debug>>:-O3>;-fno-math-errno;-ffinite-math-only;-fno-signed-zeros")
swarmsim_add_test(takeoff_flight_path_test SOURCES test/flight_path_test.cc DEPS swarmsim::takeoff)
swarmsim_add_test(takeoff_conflicts_test SOURCES test/conflicts_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_test(takeoff_batches_test SOURCES test/batches_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_test(takeoff_plan_test SOURCES test/plan_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)

# The distributed take-off agents and their participant process.
swarmsim_add_library(takeoff_agent
  SOURCES main/takeoff_messages.cc main/takeoff_agent.cc
  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation swarmsim::agent)
target_include_directories(swarmsim_takeoff_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/main)
swarmsim_add_executable(swarmsim-takeoff SOURCES main/main.cc DEPS swarmsim::takeoff_agent swarmsim::participant_main)

# The `module: takeoff` descriptor (parameters, checks, bus commands), for the scenario catalogue.
swarmsim_add_library(takeoff_descriptor SOURCES src/descriptor.cc DEPS swarmsim::scenario)
