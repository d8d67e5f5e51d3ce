#include "swarmsim/muscop/host.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "swarmsim/agent/module_host.h"
#include "swarmsim/muscop/descriptor.h"
#include "swarmsim/muscop/mission_source.h"
#include "swarmsim/muscop/muscop_agent.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::muscop {

namespace {

// Terrain following: error figures pooled over every UAV's samples, mean vertical distance.
void SummariseTerrain(nlohmann::json& metrics) {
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

// Adds swarm-wide figures to the per-agent metrics: mean wait per waypoint, mission time,
// message totals by type, the final sub-swarms (UAVs grouped by the master they ended with).
void Summarise(nlohmann::json& metrics) {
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

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  const YAML::Node& resolved = context.scenario.resolved;
  MuscopParams params = agent::BindModuleParams(MuscopTable(), context);
  if (params.landing_spacing_m < 0) params.landing_spacing_m = SafeLandingSpacingM(resolved);
  const geodesy::GeoPoint origin = world::OriginTable().Bind(resolved["origin"]).point();
  params.mission = MakeMission(params, geodesy::LocalFrame(origin));
  if (params.terrain_following.enabled) {
    // The same file as the engine's terrain (the scenario check demands one).
    params.dem = std::make_shared<const world::DemGrid>(
        world::LoadDem(resolved["world"]["dem"].as<std::string>(), origin));
  }
  return agent::ModuleHostPerUav<MuscopAgent>(context, Descriptor(), params, Summarise);
}

}  // namespace swarmsim::muscop
