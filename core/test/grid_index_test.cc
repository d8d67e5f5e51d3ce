#include "swarmsim/core/grid_index.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "swarmsim/core/random.h"

namespace swarmsim {
namespace {

enum class Purpose : std::uint32_t { kBoxes = 1 };

std::vector<Box2> RandomBoxes(int n, double extent, double size, std::uint64_t seed) {
  RandomStream rng(seed, StreamComponent::kPlanning, Purpose::kBoxes);
  std::vector<Box2> boxes;
  for (int i = 0; i < n; ++i) {
    const Vec2 lo(rng.Uniform(-extent, extent), rng.Uniform(-extent, extent));
    boxes.push_back({lo, lo + Vec2(rng.Uniform(0, size), rng.Uniform(0, size))});
  }
  return boxes;
}

// Candidates must include every box that overlaps the region (a superset), and
// nothing outside the cells the region touches.
TEST(GridIndex, CandidatesContainEveryOverlappingBox) {
  for (double cell : {1.0, 25.0, 400.0}) {
    const std::vector<Box2> boxes = RandomBoxes(500, 1000, 60, 3);
    GridIndex grid;
    grid.Build(boxes, cell);
    const std::vector<Box2> regions = RandomBoxes(200, 1200, 300, 4);
    for (const Box2& region : regions) {
      std::vector<std::uint32_t> got;
      grid.Candidates(region, got);
      ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
      ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
      for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        if (boxes[i].Overlaps(region)) {
          ASSERT_TRUE(std::binary_search(got.begin(), got.end(), i)) << "cell " << cell;
        }
      }
    }
  }
}

TEST(GridIndex, PointsAreVisitedOnceEach) {
  std::vector<Box2> points;
  for (int i = 0; i < 100; ++i) points.push_back(Box2::Point(Vec2(i % 10, i / 10)));
  GridIndex grid;
  grid.Build(points, 3.0);
  std::vector<int> seen(points.size(), 0);
  grid.ForEachInCells(Box2{Vec2(-1, -1), Vec2(20, 20)}, [&](std::uint32_t i) { ++seen[i]; });
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(GridIndex, CellCountIsCappedForSpreadOutInput) {
  const std::vector<Box2> points = {Box2::Point(Vec2(0, 0)), Box2::Point(Vec2(1e6, 1e6))};
  GridIndex grid;
  grid.Build(points, 1.0, 4096);
  EXPECT_LE(static_cast<std::size_t>(grid.cells_x()) * grid.cells_y(), 4096u);
  std::vector<std::uint32_t> got;
  grid.Candidates(Box2::Around(Vec2(1e6, 1e6), 1.0), got);
  EXPECT_EQ(got, std::vector<std::uint32_t>{1});
}

TEST(GridIndex, RegionsOffTheGridFindNothing) {
  GridIndex grid;
  grid.Build(RandomBoxes(50, 100, 5, 9), 10.0);
  std::vector<std::uint32_t> got;
  grid.Candidates(Box2::Around(Vec2(1e300, -1e300), 5.0), got);
  grid.Candidates(Box2::Around(Vec2(5000, 0), 5.0), got);
  EXPECT_TRUE(got.empty());
  GridIndex empty;
  empty.Build({}, 10.0);
  empty.Candidates(Box2::Around(Vec2(0, 0), 5.0), got);
  EXPECT_TRUE(got.empty());
}

}  // namespace
}  // namespace swarmsim
