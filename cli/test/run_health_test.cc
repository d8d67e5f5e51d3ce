// The health of a run: counted from the engine's metrics, printed, and checked by --fail-on.
#include "swarmsim/cli/run_health.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarmsim::cli {
namespace {

// The engine's metrics of a run in which two UAVs collided twice and crashed, and one
// UAV stayed in the air while landing (another is airborne in hold).
constexpr const char* kEngineMetrics =
    R"({"collisions":5,"uav_collisions":2,"crashes":2,"near_misses":3,"failed_uavs":2,)"
    R"("airborne_uavs":2,"landing_uavs":1})";

TEST(RunHealth, CountsComeFromTheEngine) {
  const std::optional<RunHealth> h = HealthOf(kEngineMetrics);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->Json().dump(),
            R"({"uav_collisions":2,"crashes":2,"near_misses":3,"failed_uavs":2,"lost_uavs":1})");
  EXPECT_EQ(h->Text(), "2 UAV collisions, 2 crashes, 3 near misses, 2 failed, 1 lost");
  // Hovering in hold where a module left it (a take-off's result) is not lost.
  EXPECT_EQ(HealthOf(R"({"uav_collisions":0,"airborne_uavs":5,"landing_uavs":0})")->lost_uavs, 0);
  EXPECT_EQ(HealthOf(R"({"uav_collisions":1,"crashes":1,"near_misses":1,"failed_uavs":0})")
                ->Text(),
            "1 UAV collision, 1 crash, 1 near miss, 0 failed, 0 lost");
  EXPECT_FALSE(HealthOf(R"({"events":3})").has_value());
  EXPECT_FALSE(HealthOf("not json").has_value());
}

TEST(RunHealth, FailOnTakesACommaListOfConditions) {
  EXPECT_EQ(ParseFailOn("collision,crash,near_miss,failed,lost").size(), 5u);
  EXPECT_EQ(ParseFailOn("lost,collision,lost"),
            (std::vector<HealthCondition>{HealthCondition::kLost, HealthCondition::kCollision}));
  for (const auto& [list, name] : std::vector<std::pair<std::string, std::string>>{
           {"collisions", "collisions"}, {"collision,", ""}, {"", ""}, {"crash,,lost", ""},
           {"lost,Crash", "Crash"}}) {
    try {
      ParseFailOn(list);
      ADD_FAILURE() << "accepted '" << list << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "'" + name + "' is not one of: collision, crash, near_miss, failed, lost");
    }
  }
}

TEST(RunHealth, FailOnReportsEachConditionThatHeld) {
  const RunHealth h = *HealthOf(kEngineMetrics);
  EXPECT_EQ(FailOnReport(h, ParseFailOn("near_miss,collision,lost")),
            "swarmsim: --fail-on near_miss: 3 near misses\n"
            "swarmsim: --fail-on collision: 2 UAV collisions\n"
            "swarmsim: --fail-on lost: 1 lost\n");
  EXPECT_EQ(FailOnReport(RunHealth{}, ParseFailOn("collision,crash,near_miss,failed,lost")), "");
  EXPECT_EQ(FailOnReport(h, {}), "");
}

}  // namespace
}  // namespace swarmsim::cli
