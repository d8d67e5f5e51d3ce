// Static world: terrain (flat or DEM), buildings, contact and proximity rules.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "swarmsim/world/building.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::engine {

// The world's DEM grid and building type (swarmsim/world).
using world::Building;
using world::DemGrid;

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
