#include "swarmsim/world/synthetic_dem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmsim::world {
namespace {

// Sum of |dh| along y = 0 from x0 to x1 at 2 m steps: the vertical distance a
// perfect terrain follower climbs and descends [m].
double TotalRiseAndFallM(SyntheticTerrain t, double x0, double x1) {
  double total = 0, prev = SyntheticHeightM(t, kDefaultTerrainSeed, x0, 0);
  for (double x = x0 + 2; x <= x1; x += 2) {
    const double h = SyntheticHeightM(t, kDefaultTerrainSeed, x, 0);
    total += std::fabs(h - prev);
    prev = h;
  }
  return total;
}

TEST(SyntheticDem, RuralHillsIsTheThesisScenarioAShape) {
  double top = -1e9, x_top = 0,
         west = SyntheticHeightM(SyntheticTerrain::kRuralHills, kDefaultTerrainSeed, 50, 0);
  for (double x = 50; x <= 3288; x += 2) {
    const double h = SyntheticHeightM(SyntheticTerrain::kRuralHills, kDefaultTerrainSeed, x, 0);
    if (h > top) top = h, x_top = x;
  }
  EXPECT_NEAR(top, 210.0, 15.0);  // "the top of the hill is around 210 meters high"
  EXPECT_GT(x_top, 1800.0);
  EXPECT_LT(west, 80.0);
  // Thesis Table 7.4: 583 m of vertical adjustment over the 3238 m mission.
  EXPECT_NEAR(TotalRiseAndFallM(SyntheticTerrain::kRuralHills, 50, 3288), 583.0, 120.0);
}

TEST(SyntheticDem, MountainHasTheThesisScenarioBRelief) {
  // Thesis Table 7.6: 2100 m of vertical adjustment over the 6193 m mission.
  EXPECT_NEAR(TotalRiseAndFallM(SyntheticTerrain::kMountain, 50, 6243), 2100.0, 400.0);
}

TEST(SyntheticDem, AWindowHasExactlyTheSamplesOfTheFullDem) {
  const DemGrid full = GenerateSyntheticDem(FullSizeSpec(SyntheticTerrain::kRuralHills));
  EXPECT_EQ(full.ncols, 1751);
  EXPECT_EQ(full.nrows, 201);
  SyntheticDemSpec w = FullSizeSpec(SyntheticTerrain::kRuralHills);
  w.x_min_m = 600;
  w.x_max_m = 700;
  w.y_min_m = -20;
  w.y_max_m = 20;
  const DemGrid win = GenerateSyntheticDem(w);
  ASSERT_EQ(win.ncols, 51);
  ASSERT_EQ(win.nrows, 21);
  for (double x : {600.0, 633.0, 700.0})
    for (double y : {-20.0, 1.0, 20.0}) EXPECT_EQ(HeightAt(win, x, y), HeightAt(full, x, y));
}

TEST(SyntheticDem, SeedsGiveDifferentTerrainsAndTheSameSeedTheSame) {
  SyntheticDemSpec a = FullSizeSpec(SyntheticTerrain::kMountain);
  a.x_max_m = 200;
  SyntheticDemSpec b = a;
  b.seed = kDefaultTerrainSeed + 1;
  EXPECT_EQ(GenerateSyntheticDem(a).heights_m, GenerateSyntheticDem(a).heights_m);
  EXPECT_NE(GenerateSyntheticDem(a).heights_m, GenerateSyntheticDem(b).heights_m);
}

// FNV-1a 64 of a file's bytes.
std::uint64_t FileChecksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ULL;
  for (char c; in.get(c);) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

// The generator's output is part of the results: a change of the procedure must be
// deliberate (update the checksums and docs/results-ch7.md together).
TEST(SyntheticDem, GeneratedFilesHaveTheirRecordedChecksums) {
  const std::string path = ::testing::TempDir() + "/synthetic_checksum.asc";
  SyntheticDemSpec rural = FullSizeSpec(SyntheticTerrain::kRuralHills);
  rural.x_min_m = 1300;  // a window of the rough centre of the hill
  rural.x_max_m = 2000;
  rural.y_min_m = -60;
  rural.y_max_m = 60;
  WriteEsriAsciiGrid(GenerateSyntheticDem(rural), path, 2);
  EXPECT_EQ(FileChecksum(path), 15644796679225917355ULL) << std::hex << FileChecksum(path);
  SyntheticDemSpec mountain = FullSizeSpec(SyntheticTerrain::kMountain);
  mountain.x_max_m = 500;
  WriteEsriAsciiGrid(GenerateSyntheticDem(mountain), path, 2);
  EXPECT_EQ(FileChecksum(path), 8482480684729583254ULL) << std::hex << FileChecksum(path);
}

TEST(SyntheticDem, BadNamesAndWindowsAreRejectedWithTheAllowedValues) {
  EXPECT_THAT([] { SyntheticTerrainNames().Parse("hills", "terrain"); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("terrain: 'hills' is not one of: rural-hills, mountain")));
  SyntheticDemSpec s;
  s.x_max_m = s.x_min_m;
  EXPECT_THROW(GenerateSyntheticDem(s), std::invalid_argument);
  // Windows and spacings that would not fit in memory or an int are refused up front.
  SyntheticDemSpec fine;
  fine.cell_size_m = 1e-300;
  EXPECT_THAT([&] { GenerateSyntheticDem(fine); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "cell_size_m: 1e-300 is outside the DEM spacings [0.01, 10000] m")));
  SyntheticDemSpec wide;
  wide.x_max_m = 1e300;
  EXPECT_THAT([&] { GenerateSyntheticDem(wide); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("window: every bound must be finite and within 1e7 m")));
  SyntheticDemSpec many;
  many.x_min_m = -5e6;
  many.x_max_m = 5e6;
  many.cell_size_m = 1;
  EXPECT_THAT([&] { GenerateSyntheticDem(many); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StartsWith("window: ")));
}

}  // namespace
}  // namespace swarmsim::world
