// swarmsim-dem: writes a synthetic DEM (docs/terrain.md) as an ESRI ASCII grid.
//   swarmsim-dem rural-hills|mountain -o FILE [--seed N] [--x-min M --x-max M --y-min M --y-max M]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "swarmsim/world/synthetic_dem.h"

int main(int argc, char** argv) {
  using namespace swarmsim::world;
  CLI::App app{"swarmsim-dem: write a synthetic DEM (docs/terrain.md) as an ESRI ASCII grid"};
  std::string terrain_name, out;
  std::uint64_t seed = kDefaultTerrainSeed;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  app.add_option("terrain", terrain_name, "rural-hills or mountain")->required();
  app.add_option("-o,--out", out, "output file (.asc)")->required();
  app.add_option("--seed", seed, "noise seed (default: kDefaultTerrainSeed, docs/terrain.md)");
  CLI::Option* ox0 = app.add_option("--x-min", x_min, "window west edge [m] (default: full size)");
  CLI::Option* ox1 = app.add_option("--x-max", x_max, "window east edge [m]");
  CLI::Option* oy0 = app.add_option("--y-min", y_min, "window south edge [m]");
  CLI::Option* oy1 = app.add_option("--y-max", y_max, "window north edge [m]");
  CLI11_PARSE(app, argc, argv);
  try {
    SyntheticDemSpec spec = FullSizeSpec(SyntheticTerrainNames().Parse(terrain_name, "terrain"));
    spec.seed = seed;
    if (*ox0) spec.x_min_m = x_min;
    if (*ox1) spec.x_max_m = x_max;
    if (*oy0) spec.y_min_m = y_min;
    if (*oy1) spec.y_max_m = y_max;
    const DemGrid g = GenerateSyntheticDem(spec);
    WriteEsriAsciiGrid(g, out, 2);
    std::printf("swarmsim-dem: %s seed %llu, %d x %d samples at %g m -> %s\n", terrain_name.c_str(),
                static_cast<unsigned long long>(seed), g.ncols, g.nrows, g.cell_size_m,
                out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-dem: %s\n", e.what());
    return 1;
  }
  return 0;
}
