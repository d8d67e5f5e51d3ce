// The shared DEM cases (dem.json) against the DEM library.
#include <gtest/gtest.h>

#include <cmath>

#include "shared_cases.h"
#include "swarmsim/world/dem.h"
#include "swarmsim/world/synthetic_dem.h"

namespace swarmsim::shared_cases {
namespace {

TEST(SharedCases, DemSampling) {
  const json doc = Load("dem.json");
  const double rel = doc.at("relative_tolerance");
  const json& g = doc.at("grid");
  world::DemGrid grid{.ncols = static_cast<int>(g.at("heights_m").at(0).size()),
                      .nrows = static_cast<int>(g.at("heights_m").size()),
                      .xll_m = g.at("xll_m"),
                      .yll_m = g.at("yll_m"),
                      .cell_size_m = g.at("cell_size_m"),
                      .heights_m = {}};
  for (const json& row : g.at("heights_m")) {
    for (const json& h : row) grid.heights_m.push_back(h);
  }
  EXPECT_EQ(world::MinHeightM(grid), g.at("min_height_m").get<double>());
  for (const json& s : doc.at("samples")) {
    SCOPED_TRACE(s.dump());
    const double want = s.at("height_m");
    EXPECT_NEAR(world::HeightAt(grid, s.at("x_m"), s.at("y_m")), want, rel * std::abs(want));
    EXPECT_EQ(world::Contains(grid, s.at("x_m"), s.at("y_m")), s.at("contains").get<bool>());
  }
  for (const json& c : doc.at("synthetic")) {
    const auto t =
        world::SyntheticTerrainNames().Parse(c.at("terrain").get<std::string>(), "terrain");
    const auto x = c.at("x_m").get<std::vector<double>>();
    const auto y = c.at("y_m").get<std::vector<double>>();
    const auto h = c.at("height_m").get<std::vector<double>>();
    ASSERT_EQ(x.size(), h.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(world::SyntheticHeightM(t, c.at("seed"), x[i], y[i]), h[i], rel * std::abs(h[i]));
    }
  }
}

}  // namespace
}  // namespace swarmsim::shared_cases
