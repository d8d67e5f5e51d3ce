// swarmsim-muscop: MUSCOP with the resilience mechanism (thesis ch. 6) as a participant process.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "muscop_agent.h"
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/world/world_params.h"

namespace {

using namespace swarmsim;

// Adds swarm-wide figures to the per-agent metrics: mean wait per waypoint, mission time,
// message totals by type, the final sub-swarms (UAVs grouped by the master they ended with).
class MuscopHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
    const auto& agents = metrics["agents"];
    std::size_t waypoints = 0;
    for (const auto& a : agents) waypoints = std::max(waypoints, a["wait_s"].size());
    nlohmann::json mean_wait = nlohmann::json::array();
    for (std::size_t k = 0; k < waypoints; ++k) {
      double sum = 0;
      int n = 0;
      for (const auto& a : agents) {
        const double w = a["wait_s"][k].get<double>();
        if (w >= 0 && a["out_of_mission"].get<std::string>().empty()) {
          sum += w;
          ++n;
        }
      }
      mean_wait.push_back(n > 0 ? sum / n : -1.0);
    }
    metrics["wait_s_mean"] = mean_wait;
    double start_s = -1, end_s = -1;
    int landed = 0, out = 0, changes = 0;
    nlohmann::json sent = nlohmann::json::object(), received = nlohmann::json::object();
    std::map<int, std::vector<int>> groups;
    for (const auto& a : agents) {
      const double fs = a["flight_start_s"].get<double>(), ls = a["land_s"].get<double>();
      if (fs >= 0 && (start_s < 0 || fs < start_s)) start_s = fs;
      if (ls > end_s) end_s = ls;
      landed += a["landed_s"].get<double>() >= 0;
      changes += a["master_changes"].get<int>();
      for (const auto& [type, count] : a["sent"].items())
        sent[type] = sent.value(type, 0) + count.get<int>();
      for (const auto& [type, count] : a["received"].items())
        received[type] = received.value(type, 0) + count.get<int>();
      if (!a["out_of_mission"].get<std::string>().empty()) {
        ++out;
      } else if (a["land_s"].get<double>() >= 0) {
        groups[a["master"].get<int>()].push_back(a["uav"].get<int>());
      }
    }
    nlohmann::json sub_swarms = nlohmann::json::array();
    for (const auto& [master, members] : groups)
      sub_swarms.push_back({{"master", master}, {"uavs", members}});
    metrics["mission_time_s"] = start_s >= 0 && end_s >= 0 ? end_s - start_s : -1.0;
    metrics["uavs_landed"] = landed;
    metrics["uavs_out_of_mission"] = out;
    metrics["master_changes"] = changes;
    metrics["sub_swarms"] = sub_swarms;
    metrics["messages_sent"] = sent;
    metrics["messages_received"] = received;
    SummariseTerrain(metrics);
  }

  // Terrain following: error figures pooled over every UAV's samples, mean vertical distance.
  static void SummariseTerrain(nlohmann::json& metrics) {
    double n = 0, sum = 0, sq = 0, within = 0, vertical = 0;
    int uavs = 0;
    for (const auto& a : metrics["agents"]) {
      const auto& t = a["terrain"];
      if (t.is_null()) continue;
      const double k = t["samples"].get<double>(), mean = t["error_mean_m"].get<double>();
      const double sigma = t["error_sigma_m"].get<double>();
      n += k;
      sum += k * mean;
      sq += (k > 1 ? (k - 1) * sigma * sigma : 0.0) + k * mean * mean;
      within += k * t["within_5m"].get<double>();
      vertical += t["vertical_distance_m"].get<double>();
      ++uavs;
    }
    if (uavs == 0) return;
    const double mean = n > 0 ? sum / n : 0.0;
    metrics["terrain"] = {
        {"error_mean_m", mean},
        {"error_sigma_m", n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0},
        {"within_5m", n > 0 ? within / n : 0.0},
        {"vertical_distance_m", vertical / uavs}};
  }
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("muscop: mission_file: cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

muscop::Mission MissionOf(const YAML::Node& p, const geodesy::LocalFrame& frame) {
  const std::string file = p["mission_file"].as<std::string>();
  const YAML::Node list = p["waypoints"];
  if (!file.empty() && list.size() > 0)
    throw std::runtime_error("muscop: give either `waypoints` or `mission_file`, not both");
  if (!file.empty()) {
    try {
      return muscop::ParseQgcWpl(ReadText(file), frame);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("muscop: mission_file " + file + ": " + e.what());
    }
  }
  if (list.size() == 0)
    throw std::runtime_error("muscop: the mission is empty: give `waypoints` or `mission_file`");
  const bool wgs84 = p["waypoint_frame"].as<std::string>() == "wgs84";
  muscop::Mission mission;
  for (const YAML::Node& w : list) {
    mission.waypoints_m.push_back(
        wgs84 ? muscop::WaypointEnu(frame, w["lat_deg"].as<double>(), w["lon_deg"].as<double>(),
                                    w["alt_m"].as<double>())
              : muscop::Enu{w["east_m"].as<double>(), w["north_m"].as<double>(),
                            w["up_m"].as<double>()});
  }
  return mission;
}

muscop::MuscopParams ParamsOf(const cosim::ParticipantContext& context) {
  const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
  const YAML::Node o = context.scenario.resolved["origin"];
  muscop::MuscopParams params;
  params.uav_count = context.scenario.uav_count();
  params.mission = MissionOf(p, geodesy::LocalFrame(world::OriginTable().Bind(o).point()));
  params.speed_mps = p["speed_mps"].as<double>();
  params.beacon_period_ns = std::llround(p["beacon_period_ms"].as<double>() * 1e6);
  params.time_to_live_ns = std::llround(p["time_to_live_s"].as<double>() * 1e9);
  params.arrival_tolerance_m = p["arrival_tolerance_m"].as<double>();
  params.start =
      p["start"].as<std::string>() == "ground" ? muscop::Start::kGround : muscop::Start::kHandOver;
  params.discovery_timeout_ns = std::llround(p["discovery_timeout_s"].as<double>() * 1e9);
  params.land_at = p["land_at"].as<std::string>() == "own_slot" ? muscop::LandAt::kOwnSlot
                                                                : muscop::LandAt::kNearMaster;
  params.landing_scale = p["landing_scale"].as<double>();
  params.reconfigure_at_waypoint = p["reconfigure_at_waypoint"].as<int>();
  params.reconfigure_module = p["reconfigure_module"].as<std::string>();
  const YAML::Node tf = p["terrain_following"];
  if (tf["enabled"].as<bool>()) {
    terrain::FollowParams f;
    f.period_s = tf["period_ms"].as<double>() * 1e-3;
    f.kp = tf["kp"].as<double>();
    f.kd = tf["kd"].as<double>();
    f.max_vertical_mps = tf["max_vertical_mps"].as<double>();
    f.max_horizontal_mps = tf["max_horizontal_mps"].as<double>();
    f.stop_fraction = tf["stop_fraction"].as<double>();
    f.look_ahead_m = tf["look_ahead_m"].as<double>();
    f.brake_decel_mps2 = tf["brake_decel_mps2"].as<double>();
    params.terrain_following = f;
    // The same file as the engine's terrain (the scenario checks that there is one).
    params.dem = std::make_shared<const world::DemGrid>(
        world::LoadEsriAsciiGrid(context.scenario.resolved["world"]["dem"].as<std::string>()));
  }
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::ParticipantMain(
      argc, argv, "swarmsim-muscop", [](const cosim::ParticipantContext& context) {
        const muscop::MuscopParams params = ParamsOf(context);
        std::vector<std::unique_ptr<agent::Agent>> agents;
        for (int i = 0; i < params.uav_count; ++i)
          agents.push_back(std::make_unique<muscop::MuscopAgent>(params));
        // A "reconfigure" bus command needs the module it hands the swarm to.
        std::vector<std::string> bus_commands;
        for (const YAML::Node& m : context.scenario.resolved["modules"]) {
          if (m["name"].as<std::string>() == params.reconfigure_module)
            bus_commands = {"reconfigure"};
        }
        return std::make_unique<MuscopHost>(context.options.name, std::move(agents), false,
                                            std::move(bus_commands));
      });
}
