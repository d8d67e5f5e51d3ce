# Benchmarks and the thesis's experiment programs: executables, not tests, named
# bench-<folder>[-<name>] (swarmsim_add_bench). bench/run-all.sh runs the benchmarks;
# their numbers go into docs/performance.md with the command and the machine.
add_subdirectory(cosim)
add_subdirectory(netsim)
swarmsim_add_bench(engine SOURCES engine/swarm_step_bench.cc DEPS swarmsim::engine)
swarmsim_add_bench(assignment SOURCES assignment_bench.cc DEPS swarmsim::assignment)
swarmsim_add_bench(takeoff SOURCES takeoff_bench.cc
                   DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
# The thesis's chapter 4–5 planning experiments (docs/results-takeoff.md).
swarmsim_add_bench(results NAME planning SOURCES results_planning.cc
                   DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
swarmsim_add_bench(vision SOURCES vision/camera_bench.cc
                   DEPS swarmsim::camera swarmsim::landing swarmsim::interface opencv_core)
# The thesis's §7.3.1 PD tuning on the engine (docs/results-ch7.md, "Terrain following").
swarmsim_add_bench(terrain NAME step-response SOURCES terrain/step_response.cc
                   DEPS swarmsim::terrain_tuning)
swarmsim_add_bench(terrain NAME profile SOURCES terrain/profile.cc
                   DEPS swarmsim::world nlohmann_json::nlohmann_json)
# The thesis's §7.1 reconfiguration planning experiments (docs/results-ch7.md).
swarmsim_add_bench(results NAME reconfig SOURCES results_reconfig.cc
                   DEPS swarmsim::reconfig swarmsim::formation)
