// Loading building footprints from GeoJSON.
//
// Accepted: a FeatureCollection whose features have Polygon or MultiPolygon
// geometry (other geometry types are an error). Only the outer ring of each
// polygon is used (courtyards are modelled as solid). Height: property
// `height` (number, or a string with a number and an optional " m"), else
// `building:levels` (number or string) times level_height_m, else
// default_height_m if it is >= 0, else an error.
//
// Coordinates: local ENU metres [x, y], or, when `wgs84` is set, [lon, lat]
// degrees converted around the scenario origin by the equirectangular
// approximation  x = R cos(lat0) (lon - lon0),  y = R (lat - lat0)  (radians,
// R = 6 378 137 m), which is within 0.1 % of true ENU over a few km.
#pragma once

#include <string>
#include <vector>

#include "swarmsim/netsim/buildings.h"

namespace swarmsim::netsim {

// How to read a GeoJSON file.
struct GeoJsonOptions {
  bool wgs84 = false;         // coordinates are [lon, lat] degrees
  double origin_lat_deg = 0;  // scenario origin (wgs84 only)
  double origin_lon_deg = 0;
  double level_height_m = 3.0;   // metres per building:levels
  double default_height_m = -1;  // height when none is given; < 0: error
};

// Parses GeoJSON text; `where` names the source in error messages. Throws
// std::invalid_argument("<where>: features[i]: <what>").
std::vector<Building> ParseGeoJsonBuildings(const std::string& text, const std::string& where,
                                            const GeoJsonOptions& options = {});

// Reads and parses a file; throws std::runtime_error when it cannot be read.
std::vector<Building> LoadGeoJsonBuildings(const std::string& path,
                                           const GeoJsonOptions& options = {});

// Converts WGS84 degrees to local ENU metres around (lat0, lon0), formula above.
Vec2 Wgs84ToLocal(double lat_deg, double lon_deg, double origin_lat_deg, double origin_lon_deg);

}  // namespace swarmsim::netsim
