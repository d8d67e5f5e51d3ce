// Building footprints from GeoJSON.
//
// Accepted: a FeatureCollection whose features have Polygon or MultiPolygon
// geometry (other geometry types are an error). Only the outer ring of each
// polygon is used (courtyards are modelled as solid). Height: property
// `height` (number, or a string with a number and an optional " m"), else
// `building:levels` (number or string) times level_height_m, else
// default_height_m if it is >= 0, else an error. Every building stands on z = 0.
//
// Coordinates: local ENU metres [x, y], or, with a `frame`, [lon, lat] degrees
// placed by the scenario's one WGS84 conversion (swarmsim/core/geodesy.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/world/building.h"

namespace swarmsim::world {

/// How to read a GeoJSON file.
struct GeoJsonOptions {
  std::optional<geodesy::LocalFrame> frame;  ///< set: coordinates are [lon, lat] degrees
  double level_height_m = 3.0;               ///< metres per building:levels
  double default_height_m = -1;              ///< height when none is given; < 0: an error
};

/// Parses GeoJSON text; `where` names the source in error messages. Throws
/// std::invalid_argument("<where>: features[i]: <what>").
std::vector<Building> ParseGeoJsonBuildings(const std::string& text, const std::string& where,
                                            const GeoJsonOptions& options = {});

/// Reads and parses a file; throws std::runtime_error when it cannot be read.
std::vector<Building> LoadGeoJsonBuildings(const std::string& path,
                                           const GeoJsonOptions& options = {});

}  // namespace swarmsim::world
