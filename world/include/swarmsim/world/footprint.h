// Geometry of a building's footprint, shared by the radio channel's ray trace and the
// scenario check that no UAV starts inside a building.
#pragma once

#include "swarmsim/core/vec.h"
#include "swarmsim/world/building.h"

namespace swarmsim::world {

/// True if (x, y) [m] lies inside the footprint of `building` (even-odd rule; a point
/// on an edge may count either way).
bool InFootprint(const Building& building, const Vec2& point_m);

}  // namespace swarmsim::world
