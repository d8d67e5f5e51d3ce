#include "swarmsim/heartbeat/descriptor.h"

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::heartbeat {

namespace {

using params::Schema;

std::shared_ptr<Schema> HeartbeatParams() {
  auto s = std::make_shared<Schema>();
  s->Double("takeoff_altitude_m", 20.0, 1.0, 500.0, "altitude every UAV climbs to [m]")
      .Double("period_ms", 200.0, 1.0, 60000.0, "heartbeat broadcast period [ms]")
      .Int("payload_bytes", 64, 16, 1472, "heartbeat size [bytes]")
      .Double("hover_s", 30.0, 0.0, 1e6, "time at altitude before landing [s]");
  return s;
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "heartbeat";
    d.doc = "The quick-start module: take off, exchange heartbeats, hover, land.";
    d.program = "swarmsim-heartbeat";
    d.params = HeartbeatParams();
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::heartbeat
