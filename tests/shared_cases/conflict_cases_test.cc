// The shared take-off cases (conflicts.json) against the assignment and take-off libraries.
#include <gtest/gtest.h>

#include <array>
#include <map>

#include "shared_cases.h"
#include "swarmsim/assignment/assignment.h"
#include "swarmsim/takeoff/batches.h"
#include "swarmsim/takeoff/conflicts.h"

namespace swarmsim::shared_cases {
namespace {

using takeoff::UavPair;

std::vector<UavPair> Pairs(const json& list) {
  std::vector<UavPair> pairs;
  for (const json& p : list) pairs.push_back({p.at(0), p.at(1)});
  return pairs;
}

void ExpectBatching(int n, const std::vector<UavPair>& conflicts, const json& want) {
  SCOPED_TRACE(want.at("method").get<std::string>());
  const takeoff::Batching got = takeoff::MakeBatches(
      n, conflicts,
      takeoff::BatchMethodNames().Parse(want.at("method").get<std::string>(), "takeoff: batching"));
  EXPECT_EQ(got.batches, want.at("batches").get<std::vector<std::vector<int>>>());
  EXPECT_EQ(takeoff::BatchMethodNames().Name(got.used), want.at("used").get<std::string>());
  EXPECT_EQ(got.recursive_batches, want.at("recursive_batches").get<int>());
  EXPECT_EQ(got.dsatur_batches, want.at("dsatur_batches").get<int>());
}

TEST(SharedCases, ConflictsAndBatchesOfPaths) {
  const json doc = Load("conflicts.json");
  int detections = 0;
  for (const json& c : doc.at("path_cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const std::vector<Vec3> ground = Layout(c.at("ground"));
    const std::vector<Vec3> air = Layout(c.at("air"));
    const std::vector<int> slot_of_uav =
        c.contains("slot_of_uav")
            ? c.at("slot_of_uav").get<std::vector<int>>()
            : assignment::Assign(ground, air,
                                 {.method = assignment::MethodNames().Parse(
                                      c.at("assignment").get<std::string>(), "assignment: method"),
                                  .count_collisions = false})
                  .slot_of_uav;
    const auto paths =
        takeoff::MakeFlightPaths(ground, air, slot_of_uav,
                                 {.sa1_height_m = c.at("path").at("sa1_height_m"),
                                  .sa2_below_slot_m = c.at("path").at("sa2_below_slot_m")});
    std::map<std::string, std::vector<UavPair>> found;
    for (const json& d : c.at("detections")) {
      const std::string name = d.at("detector");
      SCOPED_TRACE(name + " G=" + d.at("granularity_m").dump() +
                   " conservative=" + d.at("conservative").dump());
      const std::vector<UavPair> got = takeoff::DetectConflicts(
          paths, {.detector = takeoff::DetectorNames().Parse(name, "takeoff: detector"),
                  .safety_m = d.at("safety_m"),
                  .granularity_m = d.at("granularity_m"),
                  .search_range_m = d.at("search_range_m"),
                  .conservative = d.at("conservative"),
                  .box_prefilter = d.at("box_prefilter")});
      EXPECT_EQ(got, Pairs(d.at("conflicts")));
      found.try_emplace(name, got);
      ++detections;
    }
    for (const json& b : c.at("batchings")) {
      ExpectBatching(static_cast<int>(ground.size()), found.at(b.at("of")), b);
    }
  }
  EXPECT_EQ(detections, 28);  // every detection of the file was read
}

TEST(SharedCases, BatchesOfConflictGraphs) {
  const json doc = Load("conflicts.json");
  for (const json& c : doc.at("graph_cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    for (const json& b : c.at("batchings")) ExpectBatching(c.at("n"), Pairs(c.at("conflicts")), b);
  }
}

}  // namespace
}  // namespace swarmsim::shared_cases
