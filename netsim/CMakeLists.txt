# netsim: the discrete-event 802.11 channel library (docs/netsim.md).
swarmsim_add_library(netsim
  SOURCES
    src/buildings.cc
    src/config.cc
    src/config_yaml.cc
    src/dcf.cc
    src/error_model.cc
    src/geojson.cc
    src/network.cc
    src/node_grid.cc
    src/phy.cc
    src/propagation.cc
    src/random.cc
    src/simple_models.cc
    src/standalone.cc
    src/statistics.cc
  DEPS nlohmann_json::nlohmann_json yaml-cpp)

swarmsim_add_executable(swarmsim-netsim-standalone
  SOURCES tools/standalone_main.cc
  DEPS swarmsim::netsim CLI11::CLI11)

foreach(t random event_queue phy error_model network_dcf propagation buildings network_simple network_determinism geojson standalone
    )
  swarmsim_add_test(netsim_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::netsim yaml-cpp)
endforeach()
