// Synthetic DEMs for the terrain-following scenarios (thesis §7.3.2): a seeded,
// documented procedure (docs/terrain.md) that stands in for the thesis's Spanish
// 2 m DTMs. The terrain is a function of world (x, y), so a window of a DEM has
// exactly the samples of the full DEM at the same positions.
#pragma once

#include <cstdint>
#include <string>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::world {

// Which landscape.
enum class SyntheticTerrain {
  kRuralHills,  // scenario A: one ~210 m hill, gentle west side, rough centre, steep east side
  kMountain,    // scenario B: high-relief ridges and valleys around 2600 m
};

// The default noise seed: the realisation whose relief over the full missions is
// closest to the thesis's terrains (Tables 7.4 and 7.6; docs/terrain.md).
inline constexpr std::uint64_t kDefaultTerrainSeed = 13;

// What to generate: the landscape, its seed and the sampled window.
struct SyntheticDemSpec {
  SyntheticTerrain terrain = SyntheticTerrain::kRuralHills;  // the landscape
  std::uint64_t seed = kDefaultTerrainSeed;                  // noise seed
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

// Names of the landscapes: "rural-hills", "mountain".
const EnumTable<SyntheticTerrain>& SyntheticTerrainNames();

}  // namespace swarmsim::world
