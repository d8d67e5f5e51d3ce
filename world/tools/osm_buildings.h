// The conversion behind swarmsim-osm-to-geojson: the buildings of an OpenStreetMap
// input as GeoJSON (WGS84 [lon, lat], one Polygon per outer ring). Closed ways and
// multipolygon relations tagged building=* become features; `height` and
// `building:levels` are copied as given. Uses libosmium's two-pass multipolygon
// assembly.
#pragma once

#include <nlohmann/json.hpp>
#include <osmium/io/file.hpp>

namespace swarmsim::world {

/// A FeatureCollection of the buildings in `file` (a file name, or a buffer:
/// osmium::io::File(data, size, "osm")). Throws std::exception (libosmium's errors)
/// when it cannot be read or parsed.
nlohmann::json OsmBuildingsGeoJson(const osmium::io::File& file);

}  // namespace swarmsim::world
