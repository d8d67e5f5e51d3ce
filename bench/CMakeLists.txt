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
                        DEPS swarmsim::camera swarmsim::landing swarmsim::interface opencv_core)
# The thesis's §7.3.1 PD tuning on the engine (docs/results-ch7.md, "Terrain following").
swarmsim_add_executable(results_terrain_step SOURCES terrain/step_response.cc DEPS swarmsim::terrain_tuning)
swarmsim_add_executable(results_terrain_profile SOURCES terrain/profile.cc
                        DEPS swarmsim::world nlohmann_json::nlohmann_json)
# The thesis's §7.1 reconfiguration planning experiments (docs/results-ch7.md).
swarmsim_add_executable(results_reconfig SOURCES results_reconfig.cc DEPS swarmsim::reconfig swarmsim::formation)
