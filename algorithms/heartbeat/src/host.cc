#include "swarmsim/heartbeat/host.h"

#include <cstdint>

#include "swarmsim/agent/module_host.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/heartbeat/heartbeat_agent.h"

namespace swarmsim::heartbeat {

namespace {

// Adds swarm-wide totals to the per-agent metrics.
void Summarise(nlohmann::json& metrics) {
  std::int64_t sent = 0, received = 0;  // counts: written as JSON integers
  for (const auto& a : metrics["agents"]) {
    sent += a["sent"].get<std::int64_t>();
    received += a["received"].get<std::int64_t>();
  }
  const double peers = static_cast<double>(metrics["agents"].size()) - 1;
  metrics["heartbeats_sent"] = sent;
  metrics["heartbeats_received"] = received;
  const double offered = static_cast<double>(sent) * peers;
  metrics["delivery_ratio"] = offered > 0 ? static_cast<double>(received) / offered : 0.0;
}

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  const HeartbeatParams params = agent::BindModuleParams(HeartbeatTable(), context);
  return agent::ModuleHostPerUav<HeartbeatAgent>(context, Descriptor(), params, Summarise);
}

}  // namespace swarmsim::heartbeat
