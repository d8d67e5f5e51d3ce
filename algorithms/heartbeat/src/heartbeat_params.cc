#include "swarmsim/heartbeat/heartbeat_params.h"

namespace swarmsim::heartbeat {

const params::Table<HeartbeatParams>& HeartbeatTable() {
  using P = HeartbeatParams;
  using params::TimeUnit;
  static const auto table =
      params::Table<P>()
          .Number("takeoff_altitude_m", &P::takeoff_altitude_m, 1.0, 500.0,
                  "altitude every UAV climbs to [m]")
          .Duration("period_ms", &P::period_ns, TimeUnit::kMillis, 1.0, 60000.0,
                    "heartbeat broadcast period [ms]")
          .Integer("payload_bytes", &P::payload_bytes, 16, 1472, "heartbeat size [bytes]")
          .Duration("hover_s", &P::hover_ns, TimeUnit::kSeconds, 0.0, 1e6,
                    "time at altitude before landing [s]");
  return table;
}

}  // namespace swarmsim::heartbeat
