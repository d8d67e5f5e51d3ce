#include "dem_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "swarmsim/core/schema.h"

namespace swarmsim::world::dem_checks {

void Fail(const std::string& path, int line, const std::string& what) {
  throw std::invalid_argument(path + ":" + std::to_string(line) + ": " + what);
}

void CheckSampleCount(const std::string& path, int line, const std::string& key, std::int64_t ncols,
                      std::int64_t nrows) {
  if (ncols < 2 || nrows < 2)
    Fail(path, line,
         key + ": " + std::to_string(ncols) + " x " + std::to_string(nrows) +
             " samples, need at least 2 x 2");
  if (ncols > kMaxDemSamples / nrows)
    Fail(path, line,
         key + ": " + std::to_string(ncols) + " x " + std::to_string(nrows) +
             " samples, more than the maximum " + std::to_string(kMaxDemSamples));
}

void CheckPlacement(const std::string& path, int line, const std::string& key, const DemGrid& g) {
  if (!(g.cell_size_m >= kMinDemCellSizeM && g.cell_size_m <= kMaxDemCellSizeM))
    Fail(path, line,
         key + ": sample spacing " + params::ShortestText(g.cell_size_m) + " m, allowed " +
             params::ShortestText(kMinDemCellSizeM) + " to " +
             params::ShortestText(kMaxDemCellSizeM) + " m");
  const double x_end = g.xll_m + (g.ncols - 1) * g.cell_size_m;
  const double y_end = g.yll_m + (g.nrows - 1) * g.cell_size_m;
  auto inside = [](double v) { return std::abs(v) <= kMaxDemExtentM; };
  if (!(inside(g.xll_m) && inside(g.yll_m) && inside(x_end) && inside(y_end)))
    Fail(path, line,
         key + ": samples from (" + params::ShortestText(g.xll_m) + ", " +
             params::ShortestText(g.yll_m) + ") to (" + params::ShortestText(x_end) + ", " +
             params::ShortestText(y_end) + ") m, allowed within " +
             params::ShortestText(kMaxDemExtentM) + " m of the origin");
}

std::string HeightProblem(double h_m) {
  if (std::isfinite(h_m) && std::abs(h_m) <= kMaxDemAbsHeightM) return "";
  return "height " + params::ShortestText(h_m) + " m, allowed -" +
         params::ShortestText(kMaxDemAbsHeightM) + " to " +
         params::ShortestText(kMaxDemAbsHeightM) + " m";
}

void FillNodata(const std::string& path, int line, DemGrid& g) {
  double lowest = std::numeric_limits<double>::infinity();
  for (double h : g.heights_m)
    if (!std::isnan(h)) lowest = std::min(lowest, h);
  if (std::isinf(lowest)) Fail(path, line, "heights: every sample is NODATA");
  for (double& h : g.heights_m)
    if (std::isnan(h)) h = lowest;
}

}  // namespace swarmsim::world::dem_checks
