// Injected failures: what fails, and when.
#pragma once

#include <cstdint>
#include <string>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/engine/uav_index.h"

namespace swarmsim::engine {

// What fails.
enum class FaultType : std::uint8_t {
  kMotorFailure,  // rotor `motor` (or all, if -1) stops producing thrust
  kBatteryDrain,  // battery state of charge set to 0: the cut-off then stops the motors
  kGnssLoss,      // GNSS fix lost: estimate freezes, the autopilot lands (EKF failsafe)
};

// When it fails.
enum class FaultTrigger : std::uint8_t {
  kAtTime,        // at sim time at_ns (or the next physics tick)
  kNearWaypoint,  // when within distance_m of the active go-to target (0 = when the go-to
                  // completes)
  kNearPosition,  // when within distance_m of position_m
};

// One fault for one UAV; fires once.
struct Fault {
  FaultType type = FaultType::kMotorFailure;     // what fails
  FaultTrigger trigger = FaultTrigger::kAtTime;  // when
  UavIndex uav = 0;                              // which UAV
  int motor = 0;                                 // kMotorFailure: rotor index, -1 = all rotors
  std::int64_t at_ns = 0;                        // kAtTime: sim time, ns
  double distance_m = 0.0;  // kNearWaypoint / kNearPosition: trigger distance, m
  int goto_index =
      0;  // kNearWaypoint: only the UAV's N-th go-to (from 1); 0 = any (at 0 m: the first)
  std::string goto_module;         // kNearWaypoint: count only this module's go-tos ("" = all)
  Vec3 position_m = Vec3::Zero();  // kNearPosition: ENU point, m
};

// Lower-case names of the fault types ("motor_failure", "battery_drain", "gnss_loss").
const EnumTable<FaultType>& FaultTypeNames();

}  // namespace swarmsim::engine
