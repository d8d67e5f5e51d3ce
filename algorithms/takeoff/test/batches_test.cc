#include "swarmsim/takeoff/batches.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "thesis_setup.h"

namespace swarmsim::takeoff {
namespace {

using formation::Shape;
using testing::ThesisSetup;

// Thesis Fig. 5.6 (UAVs 1–4 there are 0–3 here): conflicts 1–2 and 3–4;
// batch A = {2, 4}, batch B = {1, 3}.
TEST(Batches, RecursiveGroupingReproducesFigure56) {
  const std::vector<UavPair> c{{0, 1}, {2, 3}};
  EXPECT_EQ(RecursiveGrouping(4, c), (std::vector<std::vector<int>>{{1, 3}, {0, 2}}));
  EXPECT_EQ(DsaturBatches(4, c).size(), 2u);
}

TEST(Batches, NoConflictsIsOneBatch) {
  EXPECT_EQ(RecursiveGrouping(3, {}), (std::vector<std::vector<int>>{{0, 1, 2}}));
  EXPECT_EQ(DsaturBatches(3, {}), (std::vector<std::vector<int>>{{0, 1, 2}}));
}

TEST(Batches, DsaturBeatsRecursiveOnACrown) {
  // Bipartite "crown", ids interleaved: u_i = 2i, w_i = 2i + 1, u_i
  // conflicts with every w_j, j ≠ i. Two batches suffice; the recursive
  // grouping peels off only {u_3, w_3} per round and needs four.
  std::vector<UavPair> c;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i != j) c.push_back({std::min(2 * i, 2 * j + 1), std::max(2 * i, 2 * j + 1)});
    }
  }
  const Batching b = MakeBatches(8, c, BatchMethod::kBest);
  EXPECT_EQ(b.dsatur_batches, 2);
  EXPECT_EQ(b.recursive_batches, 4);
  EXPECT_EQ(b.used, BatchMethod::kDsatur);
  EXPECT_EQ(b.batches.size(), 2u);
}

// Every batch is conflict-free by ED-CST, with either method, and DSatur
// never needs more batches than the recursive grouping on the thesis setups.
TEST(Batches, ThesisSetupsConflictFreeAndDsaturNoWorse) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto s = ThesisSetup(shape, 200, seed);
      const auto conflicts = DetectConflicts(s.paths, {.detector = Detector::kEdCst});
      const Batching b = MakeBatches(200, conflicts, BatchMethod::kBest);
      std::printf("%s seed %llu: %zu conflicts, recursive %d batches, DSatur %d batches\n",
                  formation::ShapeNames().Name(shape).c_str(),
                  static_cast<unsigned long long>(seed), conflicts.size(), b.recursive_batches,
                  b.dsatur_batches);
      EXPECT_LE(b.dsatur_batches, b.recursive_batches);
      for (BatchMethod m : {BatchMethod::kRecursiveGrouping, BatchMethod::kDsatur}) {
        const Batching one = MakeBatches(200, conflicts, m);
        std::vector<int> seen(200, 0);
        for (const auto& batch : one.batches) {
          for (std::size_t i = 0; i < batch.size(); ++i) {
            ++seen[batch[i]];
            for (std::size_t j = i + 1; j < batch.size(); ++j) {
              ASSERT_GE(PathDistance(s.paths[batch[i]], s.paths[batch[j]]), 8.0)
                  << BatchMethodNames().Name(m) << " UAVs " << batch[i] << ", " << batch[j];
            }
          }
        }
        for (int k : seen) EXPECT_EQ(k, 1);
      }
    }
  }
}

TEST(Batches, RejectsBadPairs) {
  const std::vector<UavPair> bad{{0, 0}};
  EXPECT_THROW(MakeBatches(2, bad, BatchMethod::kDsatur), std::invalid_argument);
  const std::vector<UavPair> out{{0, 5}};
  EXPECT_THROW(RecursiveGrouping(2, out), std::invalid_argument);
  EXPECT_EQ(BatchMethodNames().Find("dsatur"), BatchMethod::kDsatur);
  EXPECT_EQ(BatchMethodNames().Find("greedy"), std::nullopt);
}

}  // namespace
}  // namespace swarmsim::takeoff
