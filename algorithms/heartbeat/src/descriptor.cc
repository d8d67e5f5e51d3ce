#include "swarmsim/heartbeat/descriptor.h"

#include "swarmsim/heartbeat/heartbeat_params.h"

namespace swarmsim::heartbeat {

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    using scenario::MetricKind;
    scenario::ModuleDescriptor d;
    d.name = "heartbeat";
    d.doc = "The quick-start module: take off, exchange heartbeats, hover, land.";
    d.program = "swarmsim-heartbeat";
    d.params = HeartbeatTable().schema();
    d.metrics = {
        {"heartbeats_sent", MetricKind::kCount, "heartbeats broadcast by the whole swarm"},
        {"heartbeats_received", MetricKind::kCount, "heartbeats received by the whole swarm"},
        {"delivery_ratio", MetricKind::kRate,
         "heartbeats_received / (heartbeats_sent x (UAVs - 1))"},
        {"agents[].sent", MetricKind::kCount, "heartbeats this UAV broadcast"},
        {"agents[].received", MetricKind::kCount, "heartbeats this UAV received"},
        {"agents[].peers_heard", MetricKind::kCount, "UAVs this UAV heard at least once"},
        {"agents[].mean_latency_ms", MetricKind::kValue,
         "mean time from enqueueing to the end of reception [ms]"}};
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::heartbeat
