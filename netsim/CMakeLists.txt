# netsim: the discrete-event 802.11 channel library (docs/netsim.md).
swarmsim_add_library(netsim
  SOURCES
    src/ardusim_channel.cc
    src/buildings.cc
    src/channel.cc
    src/config.cc
    src/config_yaml.cc
    src/counters.cc
    src/dcf_channel.cc
    src/dcf_mac.cc
    src/error_model.cc
    src/frame.cc
    src/kernel.cc
    src/latency_channel.cc
    src/network.cc
    src/ofdm_phy.cc
    src/phy.cc
    src/propagation.cc
    src/propagation_loss.cc
    src/standalone.cc
    src/statistics.cc
    src/worker_pool.cc
  DEPS swarmsim::netsim_section swarmsim::world nlohmann_json::nlohmann_json yaml-cpp
       Threads::Threads)

# The declaration of `radio:` (ChannelTable) and the names of netsim's enumerations,
# without the simulator: the scenario catalogue links it.
swarmsim_add_library(netsim_section SOURCES src/channel_params.cc DEPS swarmsim::core)


foreach(t event_queue phy error_model network_dcf propagation buildings network_simple network_determinism standalone
    )
  swarmsim_add_test(netsim_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::netsim yaml-cpp)
endforeach()

# The channel on the bus (swarmsim/netsim/participant.h), and its program.
swarmsim_add_library(netsim_participant
  SOURCES src/participant/netsim_participant.cc src/participant/make_netsim_model.cc
          src/participant/standalone_command.cc
  DEPS swarmsim::netsim swarmsim::cosim swarmsim::scenario CLI11::CLI11)
swarmsim_add_executable(swarmsim-netsim SOURCES src/main.cc
  DEPS swarmsim::netsim_participant swarmsim::participant_main)

swarmsim_add_test(netsim_scenario_radio_test SOURCES test/scenario_radio_test.cc
                  DEPS swarmsim::netsim swarmsim::netsim_section swarmsim::scenario)
