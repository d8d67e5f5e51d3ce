# bench: benchmark programs (not tests); results go to docs/performance.md.
swarmsim_add_executable(assignment_bench SOURCES assignment_bench.cc DEPS swarmsim::assignment)
swarmsim_add_executable(takeoff_bench SOURCES takeoff_bench.cc
                        DEPS swarmsim::takeoff swarmsim::assignment swarmsim::formation)
