// swarmsim-osm-to-geojson: converts the buildings of an OpenStreetMap
// extract (.osm, .osm.bz2, .pbf; anything libosmium reads) into the GeoJSON
// that netsim and the engine load (WGS84 [lon, lat], one Polygon per outer
// ring). Closed ways and multipolygon relations tagged building=* become
// features; `height` and `building:levels` are copied as given, so the
// loader applies the documented rules (GeoJsonOptions), unless --levels-height
// or --default-height turn them into a `height` here. Uses libosmium's
// two-pass multipolygon assembly (osm_buildings.cc).
//
// What is left out is counted per reason on stderr: building ways with nodes
// outside the extract, not closed, with fewer than 3 distinct nodes or whose ring
// cannot be assembled; relations that cannot be assembled; nodes whose coordinates
// are not a latitude/longitude (XML input; they are dropped with a warning, and so
// is every building that uses them).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "osm_buildings.h"
#include "swarmsim/core/output_file.h"

int main(int argc, char** argv) {
  CLI::App app{"Convert OpenStreetMap buildings to GeoJSON (WGS84)"};
  std::string input, output;
  swarmsim::world::OsmImportOptions options;
  app.add_option("input", input, "OSM extract (.osm, .osm.bz2, .pbf)")->required();
  app.add_option("output", output, "GeoJSON file to write")->required();
  app.add_option("--levels-height", options.levels_height_m,
                 "write height = building:levels * M for buildings without a height [m]")
      ->check(CLI::Range(0.5, 20.0));
  app.add_option("--default-height", options.default_height_m,
                 "write height = M for buildings with neither height nor building:levels [m]")
      ->check(CLI::Range(0.0, 1000.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const swarmsim::world::OsmImport result =
        swarmsim::world::ImportOsmBuildings(osmium::io::File{input}, options);
    swarmsim::WriteOutputFile(output, result.geojson.dump(1) + "\n");
    for (const auto& [reason, count] : result.dropped) {
      std::fprintf(stderr, "swarmsim-osm-to-geojson: left out %d %s\n", count,
                   swarmsim::world::DropText(reason));
    }
    std::printf("%zu buildings written to %s\n", result.geojson["features"].size(), output.c_str());
    if (result.without_height > 0) {
      if (options.default_height_m >= 0) {
        std::printf(
            "%d of them have neither height nor building:levels: written %g m tall "
            "(--default-height)\n",
            result.without_height, options.default_height_m);
      } else {
        std::printf(
            "%d of them have neither height nor building:levels: give --default-height "
            "or world.default_building_height_m\n",
            result.without_height);
      }
    }
    if (std::fflush(stdout) != 0) throw std::runtime_error("stdout: cannot write");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-osm-to-geojson: %s\n", e.what());
    return 1;
  }
  return 0;
}
