// Fuzz target: the OpenStreetMap converter's input (swarmsim-osm-to-geojson), as
// OSM XML when it starts with '<', else as PBF. Only std::exception may come out
// (the converter reports it and exits 1).
#include <cstdint>
#include <exception>

#include "osm_buildings.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  try {
    const osmium::io::File file(text, size, size > 0 && text[0] == '<' ? "osm" : "pbf");
    (void)swarmsim::world::ImportOsmBuildings(file, {});
  } catch (const std::exception&) {
  }
  return 0;
}
