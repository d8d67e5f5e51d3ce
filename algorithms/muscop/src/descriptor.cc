#include "swarmsim/muscop/descriptor.h"

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::muscop {

namespace {

using params::Schema;

// Terrain following inside a MUSCOP mission (thesis §7.2; docs/terrain.md).
std::shared_ptr<Schema> TerrainFollowingSchema() {
  auto s = std::make_shared<Schema>();
  s->Bool("enabled", false,
          "fly every leg on velocity commands that hold each waypoint's up_m above the ground of "
          "world.dem")
      .Double("period_ms", 200.0, 10.0, 10000.0,
              "T_s: velocity update period [ms] (thesis: 200 ms)")
      .Double("kp", 1.5, 0.0, 100.0,
              "K_p: proportional gain on the altitude error [1/s] (thesis: 1.5)")
      .Double("kd", 1.9, 0.0, 100.0, "K_d: derivative gain [-] (thesis: 1.9)")
      .Double("max_vertical_mps", 5.0, 0.1, 10.0,
              "max_v_ver: vertical speed limit [m/s] (thesis: 5)")
      .Double("max_horizontal_mps", 15.0, 0.1, 30.0,
              "max_v_hor: speed toward the waypoint [m/s] (thesis: 15)")
      .Double("stop_fraction", 0.9, 0.0, 1.0,
              "horizontal speed 0 while |v_z| > this x max_vertical_mps (thesis: 0.9)")
      .Double("look_ahead_m", 8.0, 0.0, 1000.0,
              "reference altitude from the DEM this far ahead [m] (thesis: 8 rural, 4 mountain)")
      .Double("brake_decel_mps2", 2.5, 0.1, 20.0,
              "approach: speed <= sqrt(2 a d) so that the UAV stops at the waypoint [m/s^2]");
  return s;
}

std::shared_ptr<Schema> MuscopParams() {
  auto waypoint = std::make_shared<Schema>();
  waypoint->Double("east_m", 0.0, -1e7, 1e7, "waypoint_frame enu: east of the origin [m]")
      .Double("north_m", 0.0, -1e7, 1e7, "waypoint_frame enu: north of the origin [m]")
      .Double("up_m", 30.0, -1e4, 1e5, "waypoint_frame enu: above the origin [m]")
      .Double("lat_deg", 0.0, -90.0, 90.0, "waypoint_frame wgs84: latitude [deg]")
      .Double("lon_deg", 0.0, -180.0, 180.0, "waypoint_frame wgs84: longitude [deg]")
      .Double("alt_m", 30.0, -1e4, 1e5, "waypoint_frame wgs84: altitude above the origin [m]");
  auto s = std::make_shared<Schema>();
  s->Enum("start", "hand_over", {"hand_over", "ground"},
          "hand_over: UAVs come from the take-off module; ground: arm, discover, climb to waypoint "
          "0 by itself")
      .Enum("waypoint_frame", "enu", {"enu", "wgs84"}, "coordinates of `waypoints`")
      .List("waypoints", waypoint,
            "the mission of the formation centre; the last waypoint is where it lands")
      .Path("mission_file",
            "the mission as a QGroundControl `QGC WPL 110` file (instead of `waypoints`)")
      .Double("speed_mps", 10.0, 0.1, 30.0,
              "mission speed between waypoints [m/s] (capped by engine.max_speed_mps)")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0,
              "period of every UAV's broadcast [ms] (thesis: 200 ms)")
      .Double("time_to_live_s", 5.0, 0.1, 1e4,
              "a UAV silent this long is dropped at a waypoint [s] (thesis: 5 s)")
      .Double("arrival_tolerance_m", 1.5, 0.05, 100.0,
              "own estimate this close to a waypoint = reached [m]")
      .Double("discovery_timeout_s", 20.0, 0.1, 1e5,
              "start ground: set up with the UAVs heard after this [s]")
      .Enum("land_at", "near_master", {"near_master", "own_slot"},
            "where slaves land: near their current master (thesis) or below their last waypoint")
      .Double("landing_scale", 0.2, 0.0, 1.0,
              "near_master: slaves land at this fraction of their offset from it")
      .Int("reconfigure_at_waypoint", -1, -1, 100000,
           "hand the swarm to reconfigure_module at this waypoint, then fly on in the new "
           "formation (-1 = never)")
      .String("reconfigure_module", "reconfig",
              "module that reconfigures the swarm mid-air and hands it back")
      .Map("terrain_following", TerrainFollowingSchema(),
           "terrain following (thesis §7.2): up_m becomes the height above the ground");
  return s;
}

// A "reconfigure" command needs the module the swarm is handed to.
std::string RefuseReconfigure(const YAML::Node& scenario, const YAML::Node& entry) {
  const std::string target = entry["params"]["reconfigure_module"].as<std::string>();
  for (const YAML::Node& m : scenario["modules"]) {
    if (m["name"].as<std::string>() == target) return "";
  }
  return "its params.reconfigure_module '" + target + "' is not a module of the scenario";
}

// Terrain following reads the scenario's DEM: it needs one.
void Check(scenario::CheckContext& c, int i) {
  const YAML::Node tf = c.resolved()["modules"][i]["params"]["terrain_following"];
  if (tf["enabled"].as<bool>() && c.resolved()["world"]["dem"].as<std::string>().empty()) {
    c.Error("modules[" + std::to_string(i) + "].params.terrain_following.enabled",
            "needs a terrain: set world.dem");
  }
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "muscop";
    d.doc =
        "MUSCOP: the swarm flies a mission in formation, with the resilience mechanism (thesis ch. "
        "6, docs/muscop.md).";
    d.program = "swarmsim-muscop";
    d.params = MuscopParams();
    d.commands.push_back({"reconfigure",
                          "hand the swarm to its reconfigure_module at once, hovering",
                          RefuseReconfigure});
    d.check = Check;
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::muscop
