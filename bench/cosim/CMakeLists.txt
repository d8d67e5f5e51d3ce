# Lockstep cost per step: a coordinator and N idle participant processes.
swarmsim_add_bench(cosim SOURCES cosim_step_bench.cc DEPS swarmsim::cosim CLI11::CLI11)
