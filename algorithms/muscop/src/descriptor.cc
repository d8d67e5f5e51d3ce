#include "swarmsim/muscop/descriptor.h"

#include <cstdio>

#include "swarmsim/muscop/mission_source.h"
#include "swarmsim/muscop/muscop_params.h"
#include "swarmsim/scenario/catalogue.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::muscop {

namespace {

// A "reconfigure" command needs the module the swarm is handed to.
std::string RefuseReconfigure(const YAML::Node& scenario, const YAML::Node& entry) {
  const std::string target = entry["params"]["reconfigure_module"].as<std::string>();
  for (const YAML::Node& m : scenario["modules"]) {
    if (m["name"].as<std::string>() == target) return "";
  }
  return "its params.reconfigure_module '" + target + "' is not a module of the scenario";
}

// `value` in `format` (printf).
std::string Printed(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// A landing spacing written below the safe one (SafeLandingSpacingM) makes collisions likely.
void CheckLandingSpacing(scenario::CheckContext& c, int i) {
  const std::string key = "modules[" + std::to_string(i) + "].params.landing_spacing_m";
  const YAML::Node params = c.resolved()["modules"][i]["params"];
  const double spacing_m = params["landing_spacing_m"].as<double>();
  if (spacing_m < 0 && spacing_m != -1.0) {
    c.Error(key, "-1 (auto) or a distance >= 0 [m], not " + Printed("%g", spacing_m));
    return;
  }
  if (spacing_m < 0 || !c.Written(key) ||
      params["land_at"].as<std::string>() != LandAtNames().Name(LandAt::kNearMaster))
    return;
  const double safe_m = SafeLandingSpacingM(c.resolved());
  if (spacing_m >= safe_m) return;
  const double sigma_m = c.resolved()["engine"]["sensors"]["gnss_sigma_horizontal_m"].as<double>();
  c.Warning(key, (spacing_m > 0 ? "slaves land " + Printed("%g m", spacing_m) + " apart"
                                : std::string("slaves land landing_scale x their offset apart")) +
                     ", closer than " + Printed("%.1f m", safe_m) +
                     " (the vehicle's diameter + 3 x sqrt(2) x engine.sensors."
                     "gnss_sigma_horizontal_m " +
                     Printed("%g m", sigma_m) + "): UAVs are likely to collide while landing");
}

// The mission is made as the host makes it at start (waypoints or a readable,
// well-formed mission file), and terrain following reads the scenario's DEM: it needs one.
void Check(scenario::CheckContext& c, int i) {
  const std::string key = "modules[" + std::to_string(i) + "].params.";
  const YAML::Node params = c.resolved()["modules"][i]["params"];
  try {
    const world::OriginParams origin = world::OriginTable().Bind(c.resolved()["origin"]);
    MakeMission(MuscopTable().Bind(params), geodesy::LocalFrame(origin.point()));
  } catch (const MissionError& e) {
    c.Error(key + e.key(), e.problem());
  }
  if (params["terrain_following"]["enabled"].as<bool>() &&
      c.resolved()["world"]["dem"].as<std::string>().empty()) {
    c.Error(key + "terrain_following.enabled", "needs a terrain: set world.dem");
  }
  CheckLandingSpacing(c, i);
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  using scenario::MetricKind;
  static const scenario::ModuleDescriptor descriptor{
      .name = "muscop",
      .doc =
          "MUSCOP: the swarm flies a mission in formation, with the resilience mechanism (thesis "
          "ch. 6, docs/muscop.md).",
      .program = "swarmsim-muscop",
      .params = MuscopTable().schema(),
      .commands = {{"reconfigure", "hand the swarm to its reconfigure_module at once, hovering",
                    RefuseReconfigure}},
      .metrics =
          {{"wait_s_mean", MetricKind::kTime,
            "per waypoint: mean wait of the UAVs in the mission [s] (-1: nobody waited)"},
           {"mission_time_s", MetricKind::kTime,
            "from the first flight start to the last landing order [s] (-1: no flight)"},
           {"uavs_landed", MetricKind::kCount, "UAVs that landed and disarmed"},
           {"uavs_out_of_mission", MetricKind::kCount, "UAVs whose aircraft failed"},
           {"master_changes", MetricKind::kCount, "master changes seen, summed over the UAVs"},
           {"sub_swarms", MetricKind::kValue,
            "the landed UAVs grouped by their final master: [{master, uavs}]"},
           {"messages_sent", MetricKind::kCount, "messages broadcast, by type"},
           {"messages_received", MetricKind::kCount, "messages received, by type"},
           {"terrain.error_mean_m", MetricKind::kValue,
            "terrain following: mean of wanted minus actual height above the ground [m]"},
           {"terrain.error_sigma_m", MetricKind::kValue, "terrain following: its sigma [m]"},
           {"terrain.within_5m", MetricKind::kRate,
            "terrain following: share of the samples within 5 m"},
           {"terrain.vertical_distance_m", MetricKind::kValue,
            "terrain following: mean vertical distance flown per UAV [m]"},
           {"agents[].uav", MetricKind::kCount, "UAV id"},
           {"agents[].stage", MetricKind::kValue, "the agent's last protocol stage"},
           {"agents[].master", MetricKind::kCount, "its last master"},
           {"agents[].alive", MetricKind::kValue, "UAVs it considered alive at the end"},
           {"agents[].dropped", MetricKind::kValue, "UAVs it dropped, in order"},
           {"agents[].master_changes", MetricKind::kCount, "master changes it saw"},
           {"agents[].out_of_mission", MetricKind::kValue,
            "why it left the mission (\"\": did not)"},
           {"agents[].last_reached", MetricKind::kCount, "last waypoint it reached (-1: none)"},
           {"agents[].wait_s", MetricKind::kTime, "its wait per waypoint [s] (-1: not waited)"},
           {"agents[].flight_start_s", MetricKind::kTime, "when it started the flight [s]"},
           {"agents[].land_s", MetricKind::kTime, "when it started landing [s]"},
           {"agents[].landed_s", MetricKind::kTime, "when it landed [s]"},
           {"agents[].sent", MetricKind::kCount, "messages it broadcast, by type"},
           {"agents[].received", MetricKind::kCount, "messages it received, by type"},
           {"agents[].terrain", MetricKind::kValue, "its terrain-following figures (null: off)"}},
      .check = Check,
  };
  return descriptor;
}

}  // namespace swarmsim::muscop
