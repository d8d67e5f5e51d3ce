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

# The `module: takeoff` descriptor and its parameter table, for the scenario catalogue; the
# distributed take-off agents, their messages and their host (MakeHost); the program.
swarmsim_add_module(takeoff
  DESCRIPTOR src/descriptor.cc src/takeoff_agent_params.cc
  DESCRIPTOR_DEPS swarmsim::formation swarmsim::assignment swarmsim::takeoff
  AGENT src/takeoff_messages.cc src/takeoff_agent.cc src/host.cc)
swarmsim_add_test(takeoff_agent_test SOURCES test/takeoff_agent_test.cc
                  DEPS swarmsim::takeoff_agent swarmsim::test_bed)
