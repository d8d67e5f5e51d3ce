#include "swarmsim/muscop/muscop_params.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/engine/scenario_section.h"

namespace swarmsim::muscop {

const EnumTable<Start>& StartNames() {
  static const EnumTable<Start> table{{Start::kHandOver, "hand_over"}, {Start::kGround, "ground"}};
  return table;
}

const EnumTable<LandAt>& LandAtNames() {
  static const EnumTable<LandAt> table{{LandAt::kNearMaster, "near_master"},
                                       {LandAt::kOwnSlot, "own_slot"}};
  return table;
}

const EnumTable<WaypointFrame>& WaypointFrameNames() {
  static const EnumTable<WaypointFrame> table{{WaypointFrame::kEnu, "enu"},
                                              {WaypointFrame::kWgs84, "wgs84"}};
  return table;
}

namespace {

const params::Table<WaypointParams>& WaypointTable() {
  using W = WaypointParams;
  static const auto table =
      params::Table<W>()
          .Number("east_m", &W::east_m, -1e7, 1e7, "waypoint_frame enu: east of the origin [m]")
          .Number("north_m", &W::north_m, -1e7, 1e7, "waypoint_frame enu: north of the origin [m]")
          .Number("up_m", &W::up_m, kMinAltitudeM, kMaxAltitudeM,
                  "waypoint_frame enu: above the origin [m]")
          .Number("lat_deg", &W::lat_deg, -kMaxLatitudeDeg, kMaxLatitudeDeg,
                  "waypoint_frame wgs84: latitude [deg]")
          .Number("lon_deg", &W::lon_deg, -kMaxLongitudeDeg, kMaxLongitudeDeg,
                  "waypoint_frame wgs84: longitude [deg]")
          .Number("alt_m", &W::alt_m, kMinAltitudeM, kMaxAltitudeM,
                  "waypoint_frame wgs84: altitude above the origin [m]");
  return table;
}

// Terrain following inside a MUSCOP mission (thesis §7.2; docs/terrain.md).
const params::Table<TerrainFollowingParams>& TerrainFollowingTable() {
  using T = TerrainFollowingParams;
  using F = terrain::FollowParams;
  const auto follow = params::Inside(&T::follow);
  static const auto table =
      params::Table<T>()
          .Flag("enabled", &T::enabled,
                "fly every leg on velocity commands that hold each waypoint's up_m above the "
                "ground of world.dem")
          .Duration("period_ms", &T::period_ns, params::TimeUnit::kMillis, 10.0, 10000.0,
                    "T_s: velocity update period [ms] (thesis: 200 ms)")
          .Number("kp", follow(&F::kp), 0.0, 100.0,
                  "K_p: proportional gain on the altitude error [1/s] (thesis: 1.5)")
          .Number("kd", follow(&F::kd), 0.0, 100.0, "K_d: derivative gain [-] (thesis: 1.9)")
          .Number("max_vertical_mps", follow(&F::max_vertical_mps), 0.1, 10.0,
                  "max_v_ver: vertical speed limit [m/s] (thesis: 5)")
          .Number("max_horizontal_mps", follow(&F::max_horizontal_mps), 0.1, 30.0,
                  "max_v_hor: speed toward the waypoint [m/s] (thesis: 15)")
          .Number("stop_fraction", follow(&F::stop_fraction), 0.0, 1.0,
                  "horizontal speed 0 while |v_z| > this x max_vertical_mps (thesis: 0.9)")
          .Number(
              "look_ahead_m", follow(&F::look_ahead_m), 0.0, 1000.0,
              "reference altitude from the DEM this far ahead [m] (thesis: 8 rural, 4 mountain)")
          .Number("brake_decel_mps2", follow(&F::brake_decel_mps2), 0.1, 20.0,
                  "approach: speed <= sqrt(2 a d) so that the UAV stops at the waypoint [m/s^2]");
  return table;
}

}  // namespace

const params::Table<MuscopParams>& MuscopTable() {
  using P = MuscopParams;
  using params::TimeUnit;
  static const auto table =
      params::Table<P>()
          .Choice("start", &P::start, StartNames(),
                  "hand_over: UAVs come from the take-off module; ground: arm, discover, climb to "
                  "waypoint 0 by itself")
          .Choice("waypoint_frame", &P::waypoint_frame, WaypointFrameNames(),
                  "coordinates of `waypoints`")
          .Sequence("waypoints", &P::waypoints, WaypointTable(),
                    "the mission of the formation centre; the last waypoint is where it lands")
          .File("mission_file", &P::mission_file,
                "the mission as a QGroundControl `QGC WPL 110` file (instead of `waypoints`)")
          .Number("speed_mps", &P::speed_mps, 0.1, 30.0,
                  "mission speed between waypoints [m/s] (capped by engine.max_speed_mps)")
          .Duration("beacon_period_ms", &P::beacon_period_ns, TimeUnit::kMillis, 10.0, 10000.0,
                    "period of every UAV's broadcast [ms] (thesis: 200 ms)")
          .Duration("time_to_live_s", &P::time_to_live_ns, TimeUnit::kSeconds, 0.1, 1e4,
                    "a UAV silent this long is dropped at a waypoint [s] (thesis: 5 s)")
          .Number("arrival_tolerance_m", &P::arrival_tolerance_m, 0.05, 100.0,
                  "own estimate this close to a waypoint = reached [m]")
          .Duration("discovery_timeout_s", &P::discovery_timeout_ns, TimeUnit::kSeconds, 0.1, 1e5,
                    "start ground: set up with the UAVs heard after this [s]")
          .Choice("land_at", &P::land_at, LandAtNames(),
                  "where slaves land: near their current master (thesis) or below their last "
                  "waypoint")
          .Number("landing_scale", &P::landing_scale, 0.0, 1.0,
                  "near_master: slaves land at this fraction of their offset from it, or more "
                  "(landing_spacing_m)")
          .Number("landing_spacing_m", &P::landing_spacing_m, -1.0, 1e4,
                  "near_master: slaves land at least this far apart (landing_scale raised to it "
                  "over the formation's spacing, at most 1) [m]; -1 = auto: vehicle diameter + 3 "
                  "x sqrt(2) x engine.sensors.gnss_sigma_horizontal_m; 0 = landing_scale alone")
          .Integer("reconfigure_at_waypoint", &P::reconfigure_at_waypoint, -1, 100000,
                   "hand the swarm to reconfigure_module at this waypoint, then fly on in the new "
                   "formation (-1 = never)")
          .Text("reconfigure_module", &P::reconfigure_module,
                "module that reconfigures the swarm mid-air and hands it back")
          .Section("terrain_following", &P::terrain_following, TerrainFollowingTable(),
                   "terrain following (thesis §7.2): up_m becomes the height above the ground");
  return table;
}

double SafeLandingSpacingM(double gnss_sigma_horizontal_m, double vehicle_diameter_m) {
  constexpr double kSigmas = 3.0;
  return vehicle_diameter_m + kSigmas * std::sqrt(2.0) * gnss_sigma_horizontal_m;
}

double SafeLandingSpacingM(const YAML::Node& scenario) {
  const engine::EngineSection e = engine::EngineTable().Bind(scenario["engine"]);
  return SafeLandingSpacingM(e.sensors.gnss_sigma_horizontal_m,
                             2.0 * engine::AirframeParams(e.vehicle).collision_radius_m);
}

double LandingScale(const MuscopParams& params, double formation_spacing_m) {
  if (params.landing_spacing_m <= 0.0) return params.landing_scale;
  if (formation_spacing_m <= 0.0) return 1.0;
  return std::min(1.0,
                  std::max(params.landing_scale, params.landing_spacing_m / formation_spacing_m));
}

}  // namespace swarmsim::muscop
