// The observable state of one UAV (truth or estimate) and the swarm metrics.
#pragma once

#include <cstdint>
#include <limits>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::engine {

// Autopilot mode.
enum class FlightMode : std::uint8_t {
  kDisarmed,  // motors off (on the ground, or falling after a failure)
  kIdle,      // armed on the ground, motors at idle
  kTakeoff,   // climbing to the take-off altitude
  kGoto,      // flying to a target
  kVelocity,  // tracking a velocity set-point
  kHold,      // holding position
  kLand,      // landing
  kFailed,    // crashed or failed; ignores commands
};

// Lower-case mode names ("disarmed", "goto", ...).
const EnumTable<FlightMode>& FlightModeNames();

// Kinematics, battery and status of one UAV at one instant.
struct UavState {
  std::int64_t t_ns = 0;                    // sim time of the state (last physics tick), ns
  Vec3 position_m = Vec3::Zero();           // ENU position (estimate: GNSS x,y and baro z), m
  Vec3 velocity_m_s = Vec3::Zero();         // ENU velocity, m/s
  Quat attitude = Quat::Identity();         // body FLU -> world ENU
  Vec3 angular_rate_rad_s = Vec3::Zero();   // body-frame angular rate, rad/s
  double gnss_altitude_m = 0.0;             // estimate: GNSS altitude (z), m; truth: z
  bool gnss_fix = true;                     // estimate: false after a GNSS loss
  double battery_voltage_v = 0.0;           // terminal voltage, V
  double battery_soc = 1.0;                 // state of charge, 0..1
  double energy_used_wh = 0.0;              // electrical energy drawn so far, Wh
  bool armed = false;                       // motors enabled
  bool landed = true;                       // resting on ground or a roof
  FlightMode mode = FlightMode::kDisarmed;  // autopilot mode
};

// Per-UAV run metrics (truth-based).
struct UavMetrics {
  double energy_wh = 0.0;         // electrical energy used, Wh
  double distance_flown_m = 0.0;  // path length of the truth position, m
  std::int32_t collisions = 0;    // new contacts with UAVs/terrain/buildings (touchdowns excluded)
  std::int32_t crashes = 0;       // contacts above the crash speed (0 or 1)
  std::int32_t near_misses =
      0;  // encounters of this UAV with another closer than near_miss_distance_m
  double min_separation_m =
      std::numeric_limits<double>::infinity();  // closest UAV seen within near_miss_distance_m; inf
                                                // if none
  std::int32_t rejected_not_owner = 0;  // commands refused because the sender did not own the UAV
  std::int32_t rejected_other = 0;      // commands refused for any other reason
  bool failed = false;                  // crashed, motor-failed or battery-depleted
};

// Swarm-wide run metrics (truth-based); an encounter of two UAVs counts once.
struct SwarmMetrics {
  std::int32_t uav_collisions = 0;  // new contacts between two UAVs, one per pair and contact
  std::int32_t near_misses = 0;     // pairs closer than near_miss_distance_m, one per approach
  double min_separation_m =
      std::numeric_limits<double>::infinity();  // closest two UAVs came within
                                                // near_miss_distance_m; inf if never
};

}  // namespace swarmsim::engine
