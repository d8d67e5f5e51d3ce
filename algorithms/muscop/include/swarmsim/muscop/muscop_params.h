// The parameters of `module: muscop` (scenario `modules[i].params`), declared once:
// the struct every MUSCOP agent uses and the table that binds, checks and documents it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"
#include "swarmsim/muscop/mission.h"
#include "swarmsim/terrain/follower.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::muscop {

/// How the agents get their UAVs.
enum class Start {
  kHandOver,  ///< "hand_over": from the take-off module, in the air
  kGround,    ///< "ground": arm, discover, climb to waypoint 0 by itself
};
/// Names of Start: "hand_over", "ground".
const EnumTable<Start>& StartNames();

/// Where the slaves land.
enum class LandAt {
  kNearMaster,  ///< "near_master": near their current master (thesis)
  kOwnSlot,     ///< "own_slot": below their last waypoint
};
/// Names of LandAt: "near_master", "own_slot".
const EnumTable<LandAt>& LandAtNames();

/// Coordinates of the scenario's `waypoints`.
enum class WaypointFrame {
  kEnu,    ///< "enu": east_m, north_m, up_m from the origin
  kWgs84,  ///< "wgs84": lat_deg, lon_deg, alt_m above the origin
};
/// Names of WaypointFrame: "enu", "wgs84".
const EnumTable<WaypointFrame>& WaypointFrameNames();

/// One waypoint of `waypoints` as written (the frame decides which keys count).
struct WaypointParams {
  double east_m = 0.0;   ///< enu: east of the origin [m]
  double north_m = 0.0;  ///< enu: north of the origin [m]
  double up_m = 30.0;    ///< enu: above the origin [m]
  double lat_deg = 0.0;  ///< wgs84: latitude [deg]
  double lon_deg = 0.0;  ///< wgs84: longitude [deg]
  double alt_m = 30.0;   ///< wgs84: altitude above the origin [m]
};

/// `terrain_following:` (thesis §7.2, docs/terrain.md).
struct TerrainFollowingParams {
  bool enabled = false;               ///< fly every leg on the terrain follower's velocities
  TimeNs period_ns = 200 * kNsPerMs;  ///< T_s: velocity update period [ns] (thesis: 200 ms)
  terrain::FollowParams follow;       ///< the controller (its period_s is set from period_ns)
};

/// Parameters of the MUSCOP module. The table binds every member but `uav_count`,
/// `mission` and `dem`, which MakeHost derives from the scenario.
struct MuscopParams {
  int uav_count = 1;                                   ///< swarm size (from `uavs.count`)
  Start start = Start::kHandOver;                      ///< hand-over from take-off, or ground start
  WaypointFrame waypoint_frame = WaypointFrame::kEnu;  ///< coordinates of `waypoints`
  std::vector<WaypointParams> waypoints;               ///< the mission as written (or mission_file)
  std::string mission_file;                            ///< a QGC WPL 110 file, absolute ("" = none)
  double speed_mps = 10.0;                             ///< mission speed between waypoints [m/s]
  TimeNs beacon_period_ns = 200 * kNsPerMs;            ///< broadcast period [ns] (thesis: 200 ms)
  TimeNs time_to_live_ns = 5 * kNsPerS;        ///< silence after which a UAV is dropped [ns]
  double arrival_tolerance_m = 1.5;            ///< estimate this close to a waypoint = reached [m]
  TimeNs discovery_timeout_ns = 20 * kNsPerS;  ///< ground start: set up with whoever was heard
  LandAt land_at = LandAt::kNearMaster;        ///< where the slaves land
  double landing_scale = 0.2;  ///< near master: slaves land at this fraction of their offset
  /// near master: slaves land at least this far apart [m] (landing_scale is raised to it
  /// over the formation's spacing); -1 = auto (SafeLandingSpacingM), 0 = landing_scale alone
  double landing_spacing_m = -1.0;
  int reconfigure_at_waypoint = -1;  ///< hand the swarm to `reconfigure_module` when waypoint
                                     ///< k+1 is released (thesis §7.1; -1 = never)
  std::string reconfigure_module = "reconfig";  ///< module that reconfigures and hands back
  TerrainFollowingParams terrain_following;     ///< terrain following (thesis §7.2)
  Mission mission;  ///< the user's mission (formation centre), from waypoints or mission_file
  /// The map for terrain following (world.dem); set when terrain following is enabled.
  std::shared_ptr<const world::DemGrid> dem;
};

/// The declaration of MuscopParams (keys, ranges, docs).
const params::Table<MuscopParams>& MuscopTable();

/// The distance between the landing points of two slaves for them not to touch: the
/// vehicle's diameter plus 3 standard deviations of the horizontal error between two
/// GNSS estimates (sqrt(2) x `gnss_sigma_horizontal_m`: each UAV lands on its own) [m].
double SafeLandingSpacingM(double gnss_sigma_horizontal_m, double vehicle_diameter_m);

/// SafeLandingSpacingM of a resolved scenario: engine.sensors.gnss_sigma_horizontal_m and
/// the collision sphere of engine.vehicle.
double SafeLandingSpacingM(const YAML::Node& scenario);

/// The fraction of its offset from the master a slave lands at (land_at near_master):
/// `params.landing_scale`, raised to landing_spacing_m / `formation_spacing_m` so that
/// slaves land at least landing_spacing_m apart, at most 1. `formation_spacing_m` is the
/// smallest distance between two slots (0 = unknown: 1, the formation itself).
/// `params.landing_spacing_m` <= 0: landing_scale alone (MakeHost resolves -1 first).
double LandingScale(const MuscopParams& params, double formation_spacing_m);

}  // namespace swarmsim::muscop
