// A building: a footprint polygon extruded from its base to a flat roof. The one
// building type of the project: the engine collides with it, the radio channel
// traces rays through it, the viewer draws it.
#pragma once

#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::world {

/// One building.
struct Building {
  std::vector<Vec2> footprint_m;  ///< simple polygon, local ENU (x, y) [m]; >= 3 vertices,
                                  ///< either orientation, not closed (last != first)
  double base_m = 0.0;            ///< z of the footprint [m]
  double height_m = 10.0;         ///< roof above the base [m], >= 0

  /// z of the roof [m].
  double roof_m() const { return base_m + height_m; }
};

}  // namespace swarmsim::world
