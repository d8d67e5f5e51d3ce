// Static world: terrain (flat or DEM), buildings, contact and proximity rules.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace swarmsim::engine {

// A regular elevation grid (ESRI ASCII grid semantics, already in local ENU m).
struct DemGrid {
  int ncols = 0;                  // samples along x (east)
  int nrows = 0;                  // samples along y (north)
  double xll_m = 0.0;             // x of the lower-left (south-west) sample
  double yll_m = 0.0;             // y of the lower-left (south-west) sample
  double cell_size_m = 1.0;       // spacing between samples
  std::vector<double> heights_m;  // nrows*ncols, row 0 = northernmost (file order)
};

// Reads an ESRI ASCII grid (ncols/nrows/xllcorner|xllcenter/.../cellsize/
// NODATA_value header; corners are taken as sample positions). NODATA cells
// become the minimum valid height. Throws std::runtime_error "path:line: what".
DemGrid LoadEsriAsciiGrid(const std::string& path);

// A building: footprint polygon extruded from base to base + height.
struct Building {
  std::vector<std::array<double, 2>> footprint_m;  // (x, y) ENU vertices, either winding, >= 3
  double base_m = 0.0;                             // z of the footprint
  double height_m = 10.0;                          // extrusion height above base
};

// Terrain, buildings and collision rules.
struct WorldParams {
  double ground_height_m = 0.0;       // flat ground z when dem is empty
  DemGrid dem;                        // terrain; ncols == 0 means flat ground
  std::vector<Building> buildings;    // collision geometry, may be empty
  double crash_speed_m_s = 3.0;       // normal impact speed above which a contact is a crash
  double near_miss_distance_m = 5.0;  // pairs closer than this count as near misses (thesis 5 m)
  double proximity_rate_hz = 50.0;    // how often near misses are evaluated
  double contact_friction = 1.0;      // Coulomb friction of contacts
  double contact_bounce = 0.1;        // restitution of contacts
  double contact_rolling_m = 0.1;     // rolling friction of contacts (landing gear footprint), m
};

}  // namespace swarmsim::engine
