// Private: the CSTH family (Algorithms 5.1–5.5) on sampled paths.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/takeoff/conflicts.h"

namespace swarmsim::takeoff::detail {

// Conflicting pairs by CSTH with optional RSR and DTD.
std::vector<UavPair> Csth(std::span<const FlightPath> paths, const DetectorParams& params, bool rsr,
                          bool dtd);

}  // namespace swarmsim::takeoff::detail
