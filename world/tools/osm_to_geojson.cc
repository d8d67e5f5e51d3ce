// swarmsim-osm-to-geojson: converts the buildings of an OpenStreetMap
// extract (.osm, .osm.bz2, .pbf; anything libosmium reads) into the GeoJSON
// that netsim and the engine load (WGS84 [lon, lat], one Polygon per outer
// ring). Closed ways and multipolygon relations tagged building=* become
// features; `height` and `building:levels` are copied as given, so the
// loader applies the documented rules (GeoJsonOptions).
// The conversion itself is osm_buildings.cc.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>

#include "osm_buildings.h"

int main(int argc, char** argv) {
  CLI::App app{"Convert OpenStreetMap buildings to GeoJSON (WGS84)"};
  std::string input, output;
  app.add_option("input", input, "OSM extract (.osm, .osm.bz2, .pbf)")->required();
  app.add_option("output", output, "GeoJSON file to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const nlohmann::json features = swarmsim::world::OsmBuildingsGeoJson(osmium::io::File{input});
    std::ofstream out(output);
    if (!out) throw std::runtime_error(output + ": cannot write");
    out << features.dump(1) << '\n';
    std::printf("%zu buildings written to %s\n", features["features"].size(), output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-osm-to-geojson: %s\n", e.what());
    return 1;
  }
  return 0;
}
