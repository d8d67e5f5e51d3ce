// Synthetic DEMs for the terrain-following scenarios (thesis §7.3.2): a seeded,
// documented procedure (docs/terrain.md) that stands in for the thesis's Spanish
// 2 m DTMs. The terrain is a function of world (x, y), so a window of a DEM has
// exactly the samples of the full DEM at the same positions.
#pragma once

#include <cstdint>
#include <string>

#include "swarmsim/terrain/dem.h"

namespace swarmsim::terrain {

// Which landscape.
enum class SyntheticTerrain {
  kRuralHills,  // scenario A: one ~210 m hill, gentle west side, rough centre, steep east side
  kMountain,    // scenario B: high-relief ridges and valleys around 2600 m
};

// What to generate: the landscape, its seed and the sampled window.
struct SyntheticDemSpec {
  SyntheticTerrain terrain = SyntheticTerrain::kRuralHills;  // the landscape
  std::uint64_t seed = 1;                                    // noise seed
  double x_min_m = -100.0;                                   // west edge (a sample), m
  double x_max_m = 3400.0;   // east edge, m (rounded down to a sample)
  double y_min_m = -200.0;   // south edge (a sample), m
  double y_max_m = 200.0;    // north edge, m (rounded down to a sample)
  double cell_size_m = 2.0;  // sample spacing, m (thesis: 2 m)
};

// The full-size window of a landscape: rural 3.5 km x 400 m (a 3238 m mission along
// +x), mountain 6.5 km x 400 m (a 6193 m mission), both at 2 m.
SyntheticDemSpec FullSizeSpec(SyntheticTerrain terrain);

// Terrain height at world (x, y) [m], m.
double SyntheticHeightM(SyntheticTerrain terrain, std::uint64_t seed, double x_m, double y_m);

// Samples the spec's window. Throws std::invalid_argument for an empty window or
// a non-positive cell size.
DemGrid GenerateSyntheticDem(const SyntheticDemSpec& spec);

// Parses "rural-hills" / "mountain"; throws std::invalid_argument naming the allowed values.
SyntheticTerrain ParseSyntheticTerrain(const std::string& name);

}  // namespace swarmsim::terrain
