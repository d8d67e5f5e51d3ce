// The loaded world of a scenario: its terrain, its buildings (in local ENU, however
// their file gives them) and its landing pads. The engine, the radio channel and the
// camera each build their own view from this one load.
#pragma once

#include <vector>

#include "swarmsim/world/building.h"
#include "swarmsim/world/dem.h"
#include "swarmsim/world/geojson.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::world {

/// What the world holds.
struct World {
  DemGrid dem;                      ///< terrain; ncols == 0 means flat ground at z 0
  std::vector<Building> buildings;  ///< footprints in local ENU, on z = 0
  std::vector<PadParams> pads;      ///< landing pads, pad k = entry k
  BuildingHeightCounts heights;     ///< where the buildings' heights came from
};

/// Reads the files `params` names; WGS84 buildings are placed around `origin`.
/// Throws std::runtime_error / std::invalid_argument "file: what" for unreadable or
/// invalid files.
World LoadWorld(const WorldParams& params, const OriginParams& origin);

}  // namespace swarmsim::world
