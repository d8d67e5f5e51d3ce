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


foreach(t random event_queue phy error_model network_dcf propagation buildings network_simple network_determinism geojson standalone
    )
  swarmsim_add_test(netsim_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::netsim yaml-cpp)
endforeach()

# OSM -> GeoJSON converter (libosmium, header-only, from Debian's libosmium2-dev).
find_path(OSMIUM_INCLUDE_DIR osmium/version.hpp)
find_package(ZLIB)
find_package(BZip2)
find_package(EXPAT)
if(OSMIUM_INCLUDE_DIR AND ZLIB_FOUND AND BZIP2_FOUND AND EXPAT_FOUND)
  swarmsim_add_executable(swarmsim-osm-to-geojson
    SOURCES tools/osm_to_geojson.cc
    DEPS nlohmann_json::nlohmann_json CLI11::CLI11 ZLIB::ZLIB BZip2::BZip2 EXPAT::EXPAT Threads::Threads)
  target_include_directories(swarmsim-osm-to-geojson SYSTEM PRIVATE ${OSMIUM_INCLUDE_DIR})
  # GCC 12 false positive inside libosmium's builder (inlined, so SYSTEM does not hide it).
  target_compile_options(swarmsim-osm-to-geojson PRIVATE -Wno-stringop-overread)
  swarmsim_add_test(netsim_osm_to_geojson_test SOURCES test/osm_to_geojson_test.cc DEPS swarmsim::netsim)
  if(TARGET netsim_osm_to_geojson_test)
    target_compile_definitions(netsim_osm_to_geojson_test PRIVATE
      SWARMSIM_OSM_TOOL="$<TARGET_FILE:swarmsim-osm-to-geojson>")
    add_dependencies(netsim_osm_to_geojson_test swarmsim-osm-to-geojson)
  endif()
else()
  message(STATUS "libosmium not found: swarmsim-osm-to-geojson is not built (scripts/setup-deps.sh installs it)")
endif()

# The participant process: the library on the bus.
swarmsim_add_executable(swarmsim-netsim
  SOURCES main/netsim_participant.cc main/standalone_command.cc main/main.cc
  DEPS swarmsim::netsim swarmsim::participant_main CLI11::CLI11)

swarmsim_add_test(netsim_scenario_radio_test SOURCES test/scenario_radio_test.cc
                  DEPS swarmsim::netsim swarmsim::scenario)
