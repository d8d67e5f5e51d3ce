# Benchmarks: executables, not tests. bench/run-all.sh runs them; their numbers
# go into docs/performance.md with the command and the machine.
add_subdirectory(cosim)
add_subdirectory(netsim)
swarmsim_add_executable(swarmsim_engine_bench SOURCES engine/swarm_step_bench.cc DEPS swarmsim::engine)
swarmsim_add_executable(assignment_bench SOURCES assignment_bench.cc DEPS swarmsim::assignment)
swarmsim_add_executable(takeoff_bench SOURCES takeoff_bench.cc
                        DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
# The thesis's chapter 4–5 planning experiments (docs/results-takeoff.md).
swarmsim_add_executable(results_planning SOURCES results_planning.cc
                        DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_executable(camera_bench SOURCES vision/camera_bench.cc
                        DEPS swarmsim::camera swarmsim::landing opencv_core)
# The thesis's §7.1 reconfiguration planning experiments (docs/results-ch7.md).
swarmsim_add_executable(results_reconfig SOURCES results_reconfig.cc DEPS swarmsim::reconfig swarmsim::formation)
