// The conversion behind swarmsim-osm-to-geojson: the buildings of an OpenStreetMap
// input as GeoJSON (WGS84 [lon, lat], one Polygon per outer ring). Closed ways and
// multipolygon relations tagged building=* become features; `height` and
// `building:levels` are copied as given, unless the options turn them into a
// `height`. Uses libosmium's two-pass multipolygon assembly.
//
// What is left out is counted per reason: building ways with nodes outside the
// extract, not closed, with fewer than 3 distinct nodes or whose ring cannot be
// assembled; relations that cannot be assembled; nodes whose coordinates are not a
// latitude/longitude (XML files; each is dropped with a warning on stderr, and so is
// every building that uses it).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <osmium/io/file.hpp>

namespace swarmsim::world {

/// Heights the converter writes where the extract has none.
struct OsmImportOptions {
  double levels_height_m = -1;   ///< > 0: building:levels become height = levels * this [m]
  double default_height_m = -1;  ///< >= 0: height of buildings with neither [m]
};

/// Why a building was left out, in the order they are reported.
enum class OsmDrop { kBadNode, kMissingNodes, kNotClosed, kTooFewNodes, kWayRing, kRelation };

/// The reason in words ("ways that are not closed").
const char* DropText(OsmDrop d);

/// What a conversion produced.
struct OsmImport {
  nlohmann::json geojson;          ///< a FeatureCollection
  int without_height = 0;          ///< features with neither height nor building:levels
  std::map<OsmDrop, int> dropped;  ///< buildings left out, by reason (absent: none)
};

/// The buildings in `file` (a file name, or a buffer: osmium::io::File(data, size,
/// "osm")). Throws std::runtime_error "FILE:LINE: (xml): problem (column C)" on malformed
/// XML, "FILE: (xml): problem" where libosmium gives no line, "FILE: (osm version|pbf|input):
/// problem" for the rest of libosmium's errors ("(buffer)" for FILE when reading a buffer).
OsmImport ImportOsmBuildings(const osmium::io::File& file, const OsmImportOptions& options);

}  // namespace swarmsim::world
