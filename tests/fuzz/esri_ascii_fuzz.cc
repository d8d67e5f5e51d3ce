// Fuzz target: an ESRI ASCII grid, then what the engine asks of a loaded DEM (its
// lowest height, the height in its middle). Only std::runtime_error and
// std::invalid_argument may come out.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "swarmsim/world/dem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmsim;
  try {
    const world::DemGrid grid = world::LoadEsriAsciiGrid(fuzz::AsFile(data, size));
    (void)world::MinHeightM(grid);
    const double x_m = grid.xll_m + 0.5 * grid.cell_size_m * (grid.ncols - 1);
    const double y_m = grid.yll_m + 0.5 * grid.cell_size_m * (grid.nrows - 1);
    if (world::Contains(grid, x_m, y_m)) (void)world::HeightAt(grid, x_m, y_m);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
