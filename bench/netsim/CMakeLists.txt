# netsim benchmark: events/s and real-time factor vs broadcasting nodes.
swarmsim_add_bench(netsim SOURCES netsim_bench.cc DEPS swarmsim::netsim CLI11::CLI11)
