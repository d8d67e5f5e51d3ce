#include "swarmsim/takeoff/plan.h"

#include <gtest/gtest.h>

#include "thesis_setup.h"

namespace swarmsim::takeoff {
namespace {

using formation::Shape;

TEST(Plan, SequentialFurthestFirstMasterLast) {
  // Slots straight above, at 30, 60 and 45 m: path lengths 30, 60, 45.
  const std::vector<Vec3> ground{{0, 0, 0}, {20, 0, 0}, {40, 0, 0}};
  const std::vector<Vec3> air{{0, 0, 30}, {20, 0, 60}, {40, 0, 45}};
  const std::vector<int> slot{0, 1, 2};
  EXPECT_EQ(MasterUav(ground), 1);
  EXPECT_EQ(MasterCandidates(ground), (std::vector<int>{1, 0, 2}));
  TakeoffPlan p = PlanTakeoff(ground, air, slot, {.procedure = Procedure::kSequential});
  EXPECT_EQ(p.steps, (std::vector<std::vector<int>>{{1}, {2}, {0}}));
  EXPECT_EQ(p.release, Release::kPreviousArrived);
  p = PlanTakeoff(ground, air, slot, {.procedure = Procedure::kFastSequential, .master_uav = 1});
  EXPECT_EQ(p.steps, (std::vector<std::vector<int>>{{2}, {0}, {1}}));
  EXPECT_EQ(p.release, Release::kPreviousAtSa1);
  EXPECT_THROW(PlanTakeoff(ground, air, slot, {.master_uav = 3}), std::invalid_argument);
}

TEST(Plan, SemiSimultaneousBatchesCoverEveryUavOnce) {
  const auto s = testing::ThesisSetup(Shape::kCircle, 100, 9);
  const TakeoffPlan p = PlanTakeoff(s.ground, s.air, s.slot_of_uav, {});
  EXPECT_EQ(p.procedure, Procedure::kSemiSimultaneous);
  std::vector<int> seen(100, 0);
  for (const auto& step : p.steps) {
    for (int u : step) ++seen[u];
  }
  for (int k : seen) EXPECT_EQ(k, 1);
  EXPECT_LT(p.steps.size(), 100u);
  EXPECT_EQ(p.steps.size(), p.batching.batches.size());
  EXPECT_EQ(ProcedureNames().Find("fast_sequential"), Procedure::kFastSequential);
  EXPECT_EQ(ProcedureNames().Find("parallel"), std::nullopt);
}

}  // namespace
}  // namespace swarmsim::takeoff
