#include "swarmsim/world/dem.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace swarmsim::world {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// 3 x 2 samples, 5 m apart, south-west sample at (10, 20).
const char* kSmall =
    "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 5\nNODATA_value -9999\n"
    "1 2 3\n4 -9999 6\n";

TEST(Dem, ReadsTheHeaderAndReplacesNodataByTheMinimum) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_EQ(g.ncols, 3);
  EXPECT_EQ(g.nrows, 2);
  EXPECT_DOUBLE_EQ(g.xll_m, 10.0);
  EXPECT_DOUBLE_EQ(g.yll_m, 20.0);
  EXPECT_DOUBLE_EQ(g.cell_size_m, 5.0);
  EXPECT_DOUBLE_EQ(g.heights_m[4], 1.0);
}

TEST(Dem, SamplesTheCornersAndInterpolatesBilinearly) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_DOUBLE_EQ(HeightAt(g, 10, 20), 4.0);  // south-west: the last file row
  EXPECT_DOUBLE_EQ(HeightAt(g, 20, 25), 3.0);  // north-east
  EXPECT_DOUBLE_EQ(HeightAt(g, 20, 20), 6.0);  // south-east edge sample
  // Centre of the western cell: the mean of its four samples 1, 2, 4, 1.
  EXPECT_DOUBLE_EQ(HeightAt(g, 12.5, 22.5), 2.0);
  // Along the north edge, linear between 1 and 2.
  EXPECT_DOUBLE_EQ(HeightAt(g, 11, 25), 1.2);
}

TEST(Dem, OutsideTheGridTheTerrainContinuesAtItsMinimum) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_TRUE(Contains(g, 20, 25));
  EXPECT_FALSE(Contains(g, 20.01, 25));
  EXPECT_FALSE(Contains(g, 9.99, 22));
  EXPECT_DOUBLE_EQ(HeightAt(g, 100, 100), 1.0);
  EXPECT_DOUBLE_EQ(MinHeightM(g), 1.0);
}

TEST(Dem, WrittenGridReadsBackIdentically) {
  DemGrid g;
  g.ncols = 4;
  g.nrows = 3;
  g.xll_m = -6;
  g.yll_m = 2;
  g.cell_size_m = 2;
  for (int i = 0; i < 12; ++i) g.heights_m.push_back(100.0 + 0.25 * i * i);
  const std::string path = ::testing::TempDir() + "/written.asc";
  WriteEsriAsciiGrid(g, path, 2);
  const DemGrid back = LoadEsriAsciiGrid(path);
  EXPECT_EQ(back.ncols, g.ncols);
  EXPECT_EQ(back.nrows, g.nrows);
  EXPECT_DOUBLE_EQ(back.xll_m, g.xll_m);
  EXPECT_DOUBLE_EQ(back.yll_m, g.yll_m);
  EXPECT_DOUBLE_EQ(back.cell_size_m, g.cell_size_m);
  EXPECT_EQ(back.heights_m, g.heights_m);
}

TEST(Dem, ReportsBadInputWithFileAndLine) {
  auto error_of = [](const std::string& path) {
    try {
      LoadEsriAsciiGrid(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string bad_number = Write("bad_number.asc",
                                       "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize "
                                       "5\nNODATA_value -9999\n1 2 3\n4 x 6\n");
  EXPECT_EQ(error_of(bad_number), bad_number + ":8: expected a number");
  const std::string short_data =
      Write("short.asc", "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 5\n1 2 3\n4 5\n");
  EXPECT_EQ(error_of(short_data), short_data + ":7: expected 6 samples, found 5");
  const std::string bad_key =
      Write("bad_key.asc", "ncols 3\nrows 2\nxllcorner 10\nyllcorner 20\ncellsize 5\n");
  EXPECT_EQ(error_of(bad_key),
            bad_key +
                ":2: unknown header key 'rows', allowed ncols, nrows, xllcorner, yllcorner, "
                "cellsize, NODATA_value");
  EXPECT_EQ(error_of("/nonexistent/dem.asc"),
            "/nonexistent/dem.asc:0: cannot open ESRI ASCII grid");
}

}  // namespace
}  // namespace swarmsim::world
