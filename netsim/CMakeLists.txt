# swarmsim-netsim. The ideal channel stands in until the 802.11 netsim lands.
swarmsim_add_executable(swarmsim-netsim
  SOURCES ideal/ideal_netsim.cc ideal/main.cc
  DEPS swarmsim::participant_main)
