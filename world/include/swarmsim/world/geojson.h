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
//
// Errors name the file and the place: "FILE:LINE:COLUMN: not valid JSON: ..." for
// syntax, "FILE: features[i]: KEY: problem" for content.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/world/building.h"

namespace swarmsim::world {

/// The largest GeoJSON file LoadGeoJsonBuildings reads [bytes] (256 MiB).
inline constexpr std::uintmax_t kMaxGeoJsonBytes = std::uintmax_t{256} << 20;

/// How to read a GeoJSON file.
struct GeoJsonOptions {
  std::optional<geodesy::LocalFrame> frame;  ///< set: coordinates are [lon, lat] degrees
  double level_height_m = 3.0;               ///< metres per building:levels
  double default_height_m = -1;              ///< height when none is given; < 0: an error
};

/// Where the heights of the loaded buildings came from (one count per footprint).
struct BuildingHeightCounts {
  int given = 0;         ///< property `height`
  int from_levels = 0;   ///< `building:levels` times level_height_m
  int from_default = 0;  ///< neither: default_height_m

  /// Every footprint.
  int total() const { return given + from_levels + from_default; }
};

/// Parses GeoJSON text; `where` names the source in error messages. Throws
/// std::invalid_argument (messages above). `counts`, when not null, receives where
/// the heights came from.
std::vector<Building> ParseGeoJsonBuildings(const std::string& text, const std::string& where,
                                            const GeoJsonOptions& options = {},
                                            BuildingHeightCounts* counts = nullptr);

/// Reads and parses a file; throws std::runtime_error "PATH: problem" when it is not a
/// regular file, cannot be read or is larger than kMaxGeoJsonBytes.
std::vector<Building> LoadGeoJsonBuildings(const std::string& path,
                                           const GeoJsonOptions& options = {},
                                           BuildingHeightCounts* counts = nullptr);

}  // namespace swarmsim::world
