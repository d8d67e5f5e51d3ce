// Terrain following (thesis §7.2) inside a MUSCOP mission, through engine (ODE
// heightfield of the DEM, crash detection), netsim and the MUSCOP agents: the full
// 3238 m mission of the thesis's scenario A over the synthetic rural DEM written by
// `swarmsim-dem`, at the thesis's 10 m/s. Judged on the engine's truth: the true height
// above the ground and the speed of every UAV, every 10 ms step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kHeightAglM = 20.0;

// The DEM and the three scenarios, in one folder (the scenarios name the DEM relatively).
const std::string& Folder() {
  static const std::string dir = [] {
    // One folder per test program run: ctest runs each test in its own process, maybe in parallel.
    const std::string d = FreshDir(std::string("terrain_") +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const CommandResult r = Shell(std::string(SWARMSIM_BIN_DIR) + "/swarmsim-dem rural-hills -o " +
                                  d + "/terrain_rural_window.asc --y-min -60 --y-max 60");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* s :
         {"terrain_rural_tf.yaml", "terrain_rural_flat.yaml", "terrain_rural_no_tf.yaml"})
      fs::copy_file(TestScenario(s), d + "/" + s, fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

struct TerrainRun {
  std::string out;
  nlohmann::json metrics;
};

// Runs scenario `name` (once per test program).
const TerrainRun& RunOf(const std::string& name) {
  static std::map<std::string, TerrainRun> runs;
  auto it = runs.find(name);
  if (it != runs.end()) return it->second;
  const std::string out = Folder() + "/out_" + name;
  const CommandResult r = Swarmsim("run " + Folder() + "/" + name + ".yaml --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  return runs[name] = TerrainRun{out, run["metrics"]};
}

std::vector<nlohmann::json> Events(const std::string& out) {
  std::vector<nlohmann::json> events;
  std::istringstream lines(ReadFile(out + "/events.jsonl"));
  for (std::string line; std::getline(lines, line);) events.push_back(nlohmann::json::parse(line));
  return events;
}

// One UAV's mission leg: from leaving waypoint 0 to reaching waypoint 1.
struct Leg {
  double start_s = -1, end_s = -1;
  double energy_wh = 0;             // drawn during the leg
  std::vector<double> agl_error_m;  // true height above the ground minus the wanted 20 m
};

std::map<int, Leg> Legs(const TerrainRun& run, const world::DemGrid& dem) {
  std::map<int, Leg> legs;
  for (const auto& e : Events(run.out)) {
    if (e["kind"] == "muscop_wait_end" && e["waypoint"] == 0)
      legs[e["uav"].get<int>()].start_s = e["t_s"];
    if (e["kind"] == "muscop_waypoint_reached" && e["waypoint"] == 1)
      legs[e["uav"].get<int>()].end_s = e["t_s"];
  }
  std::istringstream rows(ReadFile(run.out + "/trajectories.csv"));
  std::string line;
  std::getline(rows, line);  // t_s,uav,x_m,y_m,z_m,...,energy_wh
  std::map<int, double> energy_at_start;
  while (std::getline(rows, line)) {
    std::vector<double> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(std::stod(c));
    Leg& leg = legs[static_cast<int>(f[1])];
    const double t = f[0];
    if (t < leg.start_s || leg.end_s < 0 || t > leg.end_s) continue;
    if (!energy_at_start.count(static_cast<int>(f[1])))
      energy_at_start[static_cast<int>(f[1])] = f.back();
    leg.energy_wh = f.back() - energy_at_start[static_cast<int>(f[1])];
    leg.agl_error_m.push_back(f[4] - world::HeightAt(dem, f[2], f[3]) - kHeightAglM);
  }
  return legs;
}

world::DemGrid Dem() { return world::LoadEsriAsciiGrid(Folder() + "/terrain_rural_window.asc"); }

TEST(Terrain, EveryUavHoldsItsHeightAboveTheGroundWithin5mAtLeast99PercentOfTheTime) {
  const TerrainRun& tf = RunOf("terrain_rural_tf");
  EXPECT_EQ(tf.metrics["engine"]["crashes"], 0);
  EXPECT_EQ(tf.metrics["engine"]["collisions"], 0);
  EXPECT_EQ(tf.metrics["muscop"]["uavs_landed"], 2);
  const world::DemGrid dem = Dem();
  const auto legs = Legs(tf, dem);
  ASSERT_EQ(legs.size(), 2u);
  for (const auto& [uav, leg] : legs) {
    ASSERT_GT(leg.agl_error_m.size(), 30000u) << "uav " << uav;  // >= 300 s at 100 Hz
    int within = 0;
    double lowest = 1e9;
    for (double e : leg.agl_error_m) {
      within += std::fabs(e) < 5.0;
      lowest = std::min(lowest, e + kHeightAglM);
    }
    EXPECT_GE(within, 0.99 * static_cast<double>(leg.agl_error_m.size())) << "uav " << uav;
    EXPECT_GT(lowest, 12.0) << "uav " << uav;
  }
  // The agents' own figures (on their estimates) agree.
  EXPECT_GE(tf.metrics["muscop"]["terrain"]["within_5m"].get<double>(), 0.99);
  EXPECT_LT(std::fabs(tf.metrics["muscop"]["terrain"]["error_mean_m"].get<double>()), 1.0);
  // Each UAV climbed and descended with its own ground (thesis: 583 m).
  for (const auto& a : tf.metrics["muscop"]["agents"]) {
    EXPECT_GT(a["terrain"]["vertical_distance_m"].get<double>(), 450.0);
    EXPECT_LT(a["terrain"]["vertical_distance_m"].get<double>(), 650.0);
  }
}

TEST(Terrain, FollowingTheGroundCostsLessThan10PercentFlightTime) {
  const world::DemGrid dem = Dem();
  const auto tf = Legs(RunOf("terrain_rural_tf"), dem);
  const auto flat = Legs(RunOf("terrain_rural_flat"), dem);
  EXPECT_EQ(RunOf("terrain_rural_flat").metrics["engine"]["crashes"], 0);
  for (const auto& [uav, leg] : tf) {
    const Leg& base = flat.at(uav);
    const double tf_s = leg.end_s - leg.start_s, base_s = base.end_s - base.start_s;
    EXPECT_GT(base_s, 323.8);  // 3238 m at <= 10 m/s
    EXPECT_GT(tf_s, base_s);
    EXPECT_LT(tf_s, 1.10 * base_s)
        << "uav " << uav << ": " << tf_s << " s against " << base_s << " s";
    EXPECT_GT(leg.energy_wh, base.energy_wh);  // climbing costs energy
  }
}

// At 10 m/s the UAVs meet the slope below the engine's crash speed (3 m/s): they hit
// the hill and stay pressed against it, short of the last waypoint.
TEST(Terrain, WithoutTerrainFollowingTheSameMissionRunsIntoTheHill) {
  const TerrainRun& low = RunOf("terrain_rural_no_tf");
  std::map<int, int> terrain_hits;
  for (const auto& e : Events(low.out)) {
    if ((e["kind"] == "crash" || e["kind"] == "collision") && e["with"] == "terrain") {
      ++terrain_hits[e["uav"].get<int>()];
      EXPECT_LT(e["x_m"].get<double>(), 1000.0);  // the first slope above 80 m
    }
    EXPECT_FALSE(e["kind"] == "muscop_waypoint_reached" && e["waypoint"] == 1) << e.dump();
  }
  EXPECT_EQ(terrain_hits.size(), 2u);
  EXPECT_EQ(low.metrics["muscop"]["uavs_landed"], 0);
}

// The agents' `stopped_s` is the time their UAV was truly slower than 1 m/s while it
// followed the velocity set-points: the engine's trajectory (every 10 ms step) agrees
// to 0.1 s.
TEST(Terrain, StoppedTimeIsTheTimeTheUavIsTrulySlowerThan1MetrePerSecond) {
  const TerrainRun& tf = RunOf("terrain_rural_tf");
  std::map<int, double> truth_s;
  std::istringstream rows(ReadFile(tf.out + "/trajectories.csv"));
  std::string line;
  std::getline(rows, line);  // t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,...,mode (18),...
  std::map<int, double> last_t;
  while (std::getline(rows, line)) {
    std::vector<double> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(std::stod(c));
    const int uav = static_cast<int>(f[1]);
    const double dt = last_t.count(uav) ? f[0] - last_t[uav] : 0.0;
    last_t[uav] = f[0];
    if (f[18] == 5 && std::hypot(f[5], f[6]) < 1.0) truth_s[uav] += dt;  // MODE_VELOCITY
  }
  ASSERT_EQ(tf.metrics["muscop"]["agents"].size(), 2u);
  for (const auto& a : tf.metrics["muscop"]["agents"]) {
    const int uav = a["uav"].get<int>();
    const double stopped_s = a["terrain"]["stopped_s"].get<double>();
    EXPECT_NEAR(stopped_s, truth_s[uav], 0.1) << "uav " << uav;
    EXPECT_GT(a["terrain"]["switch_held_s"].get<double>(), stopped_s) << "uav " << uav;
  }
}

TEST(Terrain, TheSameScenarioFliesBitForBitTheSameAgain) {
  const TerrainRun& first = RunOf("terrain_rural_tf");
  const std::string again = Folder() + "/out_again";
  const CommandResult r =
      Swarmsim("run " + Folder() + "/terrain_rural_tf.yaml --quiet --out " + again);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(again + "/trajectories.csv"), ReadFile(first.out + "/trajectories.csv"));
  EXPECT_EQ(ReadFile(again + "/events.jsonl"), ReadFile(first.out + "/events.jsonl"));
}

}  // namespace
}  // namespace swarmsim::testing
