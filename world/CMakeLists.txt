# world: what the engine, the radio channel and the cameras each see of the same
# world — terrain (DEMs: ESRI ASCII, seeded synthetic landscapes), buildings (one
# type, GeoJSON and OpenStreetMap import) and the scenario's world section.
swarmsim_add_library(world
  SOURCES src/footprint.cc src/dem.cc src/esri_ascii.cc src/synthetic_dem.cc src/geojson.cc
          src/world_params.cc
          src/world.cc
  DEPS swarmsim::core)
foreach(t dem synthetic_dem geojson footprint)
  swarmsim_add_test(world_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::world)
endforeach()

# swarmsim-dem: writes a synthetic DEM (docs/terrain.md).
swarmsim_add_executable(swarmsim-dem SOURCES tools/swarmsim_dem.cc DEPS swarmsim::world CLI11::CLI11)

# swarmsim-osm-to-geojson (libosmium, header-only, from Debian's libosmium2-dev).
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
  swarmsim_add_test(world_osm_to_geojson_test SOURCES test/osm_to_geojson_test.cc DEPS swarmsim::world)
  if(TARGET world_osm_to_geojson_test)
    target_compile_definitions(world_osm_to_geojson_test PRIVATE
      SWARMSIM_OSM_TOOL="$<TARGET_FILE:swarmsim-osm-to-geojson>")
    add_dependencies(world_osm_to_geojson_test swarmsim-osm-to-geojson)
  endif()
else()
  message(STATUS "libosmium not found: swarmsim-osm-to-geojson is not built (scripts/setup-deps.sh installs it)")
endif()
