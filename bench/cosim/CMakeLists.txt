swarmsim_add_executable(swarmsim-bench-cosim SOURCES cosim_step_bench.cc DEPS swarmsim::cosim CLI11::CLI11)
