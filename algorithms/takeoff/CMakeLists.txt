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
