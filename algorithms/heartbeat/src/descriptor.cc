#include "swarmsim/heartbeat/descriptor.h"

#include "swarmsim/heartbeat/heartbeat_params.h"

namespace swarmsim::heartbeat {

const scenario::ModuleDescriptor& Descriptor() {
  using scenario::MetricKind;
  static const scenario::ModuleDescriptor descriptor{
      .name = "heartbeat",
      .doc = "The quick-start module: take off, exchange heartbeats, hover, land.",
      .program = "swarmsim-heartbeat",
      .params = HeartbeatTable().schema(),
      .metrics = {{"heartbeats_sent", MetricKind::kCount,
                   "heartbeats broadcast by the whole swarm"},
                  {"heartbeats_received", MetricKind::kCount,
                   "heartbeats received by the whole swarm"},
                  {"delivery_ratio", MetricKind::kRate,
                   "heartbeats_received / (heartbeats_sent x (UAVs - 1))"},
                  {"agents[].sent", MetricKind::kCount, "heartbeats this UAV broadcast"},
                  {"agents[].received", MetricKind::kCount, "heartbeats this UAV received"},
                  {"agents[].peers_heard", MetricKind::kCount, "UAVs this UAV heard at least once"},
                  {"agents[].mean_latency_ms", MetricKind::kValue,
                   "mean time from enqueueing to the end of reception [ms]"}},
  };
  return descriptor;
}

}  // namespace swarmsim::heartbeat
