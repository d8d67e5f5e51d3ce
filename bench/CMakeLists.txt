# bench: benchmarks and scaling harness (executables, not tests). Results in docs/performance.md.
swarmsim_add_executable(swarmsim_engine_bench SOURCES engine/swarm_step_bench.cc DEPS swarmsim::engine)
