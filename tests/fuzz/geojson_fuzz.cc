// Fuzz target: GeoJSON buildings, in local metres and in WGS84 degrees. Only
// std::invalid_argument may come out.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "swarmsim/world/geojson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmsim;
  const std::string text = fuzz::AsText(data, size);
  world::GeoJsonOptions degrees;
  degrees.frame = geodesy::LocalFrame({39.4823, -0.3464, 0.0});
  degrees.default_height_m = 10.0;
  for (const world::GeoJsonOptions& options : {world::GeoJsonOptions{}, degrees}) {
    try {
      (void)world::ParseGeoJsonBuildings(text, "fuzz.geojson", options);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
