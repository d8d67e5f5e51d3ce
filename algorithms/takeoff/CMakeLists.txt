swarmsim_add_library(takeoff SOURCES src/flight_path.cc src/conflicts.cc src/csth.cc src/batches.cc
                     src/plan.cc DEPS swarmsim::geometry)
# CSTH's point-to-points loop is the hot loop: let it vectorise, with the same flags in every
# build type so that Debug and Release plan the same take-off. -ffinite-math-only and
# -fno-signed-zeros let GCC vectorise its minimum over squared distances, which are finite
# and never -0, so the minimum is the same in any order; without them CSTH is about 2x slower.
set_source_files_properties(src/csth.cc PROPERTIES COMPILE_OPTIONS
                            "-O3;-fno-math-errno;-ffinite-math-only;-fno-signed-zeros")
swarmsim_add_test(takeoff_flight_path_test SOURCES test/flight_path_test.cc DEPS swarmsim::takeoff)
swarmsim_add_test(takeoff_conflicts_test SOURCES test/conflicts_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_test(takeoff_batches_test SOURCES test/batches_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_test(takeoff_plan_test SOURCES test/plan_test.cc
                  DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)

# The `module: takeoff` descriptor and its parameter table, for the scenario catalogue.
swarmsim_add_library(takeoff_descriptor
  SOURCES src/descriptor.cc src/takeoff_agent_params.cc
  DEPS swarmsim::scenario swarmsim::formation swarmsim::assignment swarmsim::takeoff)

# The distributed take-off agents, their messages and their host (MakeHost), and the program.
swarmsim_add_library(takeoff_agent
  SOURCES src/takeoff_messages.cc src/takeoff_agent.cc src/host.cc
  DEPS swarmsim::takeoff_descriptor swarmsim::takeoff swarmsim::assignment swarmsim::formation
       swarmsim::agent)
swarmsim_add_executable(swarmsim-takeoff SOURCES src/main.cc
                        DEPS swarmsim::takeoff_agent swarmsim::module_main)
swarmsim_add_test(takeoff_agent_test SOURCES test/takeoff_agent_test.cc
                  DEPS swarmsim::takeoff_agent swarmsim::test_bed)
