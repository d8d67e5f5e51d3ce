// The parameters of `module: heartbeat` (scenario `modules[i].params`), declared once.
#pragma once

#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"

namespace swarmsim::heartbeat {

/// What every heartbeat agent does; the table binds all but `uav_count`.
struct HeartbeatParams {
  double takeoff_altitude_m = 20;     ///< climb to this altitude [m]
  TimeNs period_ns = 200 * kNsPerMs;  ///< broadcast period [ns]
  int payload_bytes = 64;             ///< heartbeat size [bytes], >= 16
  TimeNs hover_ns = 30 * kNsPerS;     ///< time at altitude before landing [ns]
  int uav_count = 1;                  ///< swarm size, for "heard everyone" (from `uavs.count`)
};

/// The declaration of HeartbeatParams (keys, ranges, docs).
const params::Table<HeartbeatParams>& HeartbeatTable();

}  // namespace swarmsim::heartbeat
