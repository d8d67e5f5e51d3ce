# world: what the engine, the radio channel and the cameras each see of the same
# world — terrain (DEMs: ESRI ASCII, GDAL rasters, seeded synthetic landscapes), buildings (one
# type, GeoJSON and OpenStreetMap import) and the scenario's world section.
swarmsim_add_library(world
  SOURCES src/footprint.cc src/dem.cc src/dem_checks.cc src/dem_file.cc src/esri_ascii.cc src/gdal_raster.cc
          src/synthetic_dem.cc src/geojson.cc src/world_params.cc src/world.cc
  DEPS swarmsim::core)
target_link_libraries(swarmsim_world PRIVATE GDAL::GDAL)
foreach(t dem synthetic_dem geojson footprint)
  swarmsim_add_test(world_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::world)
endforeach()
if(TARGET world_dem_test)
  target_link_libraries(world_dem_test PRIVATE GDAL::GDAL)  # the test makes its GeoTIFFs
endif()

# swarmsim-dem: writes a synthetic DEM (docs/terrain.md).
swarmsim_add_executable(swarmsim-dem SOURCES tools/swarmsim_dem.cc DEPS swarmsim::world CLI11::CLI11)

# swarmsim-osm-to-geojson (libosmium, header-only, from Debian's libosmium2-dev).
find_path(OSMIUM_INCLUDE_DIR osmium/version.hpp)
find_package(ZLIB)
find_package(BZip2)
find_package(EXPAT)
if(OSMIUM_INCLUDE_DIR AND ZLIB_FOUND AND BZIP2_FOUND AND EXPAT_FOUND)
  # The conversion (tools/osm_buildings.h), for the program and its fuzz target.
  add_library(swarmsim_osm_import STATIC tools/osm_buildings.cc)
  add_library(swarmsim::osm_import ALIAS swarmsim_osm_import)
  target_include_directories(swarmsim_osm_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_include_directories(swarmsim_osm_import SYSTEM PUBLIC ${OSMIUM_INCLUDE_DIR})
  target_link_libraries(swarmsim_osm_import PUBLIC nlohmann_json::nlohmann_json ZLIB::ZLIB BZip2::BZip2
                                                   EXPAT::EXPAT Threads::Threads)
  swarmsim_target_options(swarmsim_osm_import)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 false positive inside libosmium's builder (inlined, so SYSTEM does not hide it).
    target_compile_options(swarmsim_osm_import PRIVATE -Wno-stringop-overread)
  endif()
  swarmsim_add_executable(swarmsim-osm-to-geojson
    SOURCES tools/osm_to_geojson.cc DEPS swarmsim::osm_import swarmsim::core CLI11::CLI11)
  swarmsim_add_test(world_osm_to_geojson_test SOURCES test/osm_to_geojson_test.cc DEPS swarmsim::world)
  if(TARGET world_osm_to_geojson_test)
    target_compile_definitions(world_osm_to_geojson_test PRIVATE
      SWARMSIM_OSM_TOOL="$<TARGET_FILE:swarmsim-osm-to-geojson>")
    add_dependencies(world_osm_to_geojson_test swarmsim-osm-to-geojson)
  endif()
else()
  message(STATUS "libosmium not found: swarmsim-osm-to-geojson is not built (scripts/setup-deps.sh installs it)")
endif()
