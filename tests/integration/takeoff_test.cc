// The distributed take-off (thesis ch. 5) through engine, netsim and the
// take-off agents: every UAV ends in its slot, no pair ever comes closer than
// the safety distance, and the protocol survives a lossy channel.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

// Last truth position of every UAV in trajectories.csv.
std::map<int, std::array<double, 3>> FinalPositions(const std::string& out) {
  std::map<int, std::array<double, 3>> last;
  std::istringstream rows(ReadFile(out + "/trajectories.csv"));
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::string t, uav, x, y, z;
    std::getline(cells, t, ',');
    std::getline(cells, uav, ',');
    std::getline(cells, x, ',');
    std::getline(cells, y, ',');
    std::getline(cells, z, ',');
    last[std::stoi(uav)] = {std::stod(x), std::stod(y), std::stod(z)};
  }
  return last;
}

TEST(Takeoff, SemiSimultaneous25UavsEndInTheirSlotsAndNeverCloserThanSafety) {
  std::string out = FreshDir("takeoff_25");
  CommandResult r = Swarmsim("run " + TestScenario("takeoff_25.yaml") + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  const auto& plan = run["metrics"]["takeoff"]["plan"];
  EXPECT_EQ(plan["uavs"], 25);
  EXPECT_EQ(plan["procedure"], "semi_simultaneous");
  EXPECT_GE(plan["steps"].get<int>(), 2);
  EXPECT_LT(plan["steps"].get<int>(), 25);
  EXPECT_GT(plan["takeoff_time_s"].get<double>(), 10.0);
  EXPECT_EQ(run["metrics"]["takeoff"]["uavs_in_slot"], 25);
  // The engine reports pairs closer than engine.near_miss_m = 8 m, the safety distance.
  EXPECT_EQ(run["metrics"]["engine"]["near_misses"], 0);
  EXPECT_TRUE(run["metrics"]["engine"]["min_separation_m"].is_null());
  EXPECT_EQ(run["metrics"]["engine"]["collisions"], 0);
  std::vector<nlohmann::json> in_slot = Events(out, "takeoff_in_slot");
  ASSERT_EQ(in_slot.size(), 25u);
  auto final = FinalPositions(out);
  for (const auto& e : in_slot) {
    const auto& p = final.at(e["uav"].get<int>());
    const auto& slot = e["slot_m"];
    double d = std::hypot(p[0] - slot[0].get<double>(), p[1] - slot[1].get<double>(), p[2] - slot[2].get<double>());
    EXPECT_LT(d, 1.0) << "UAV " << e["uav"] << " ended " << d << " m from its slot";
  }
}

TEST(Takeoff, CompletesOverALossyChannelAndHandsOverToTheNextPhase) {
  std::string out = FreshDir("takeoff_lossy");
  CommandResult r = Swarmsim("run " + TestScenario("takeoff_lossy_handover.yaml") + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_TRUE(run["ended_early"].get<bool>());  // both modules finished
  EXPECT_LT(run["metrics"]["netsim"]["delivery_ratio"].get<double>(), 0.9);  // the channel is lossy
  EXPECT_EQ(Events(out, "takeoff_complete").size(), 1u);
  EXPECT_EQ(Events(out, "hand_over").size(), 9u);
  EXPECT_EQ(Events(out, "heartbeat_start").size(), 9u);
  EXPECT_EQ(Events(out, "touchdown").size(), 9u);
  EXPECT_EQ(run["metrics"]["engine"]["commands_rejected_not_owner"], 0);
  EXPECT_EQ(run["metrics"]["engine"]["crashes"], 0);
}

}  // namespace
}  // namespace swarmsim::testing
