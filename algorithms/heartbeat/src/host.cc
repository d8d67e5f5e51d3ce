#include "swarmsim/heartbeat/host.h"

#include "swarmsim/agent/module_host.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/heartbeat/heartbeat_agent.h"

namespace swarmsim::heartbeat {

namespace {

// Adds swarm-wide totals to the per-agent metrics.
void Summarise(nlohmann::json& metrics) {
  double sent = 0, received = 0;
  for (const auto& a : metrics["agents"]) {
    sent += a["sent"].get<double>();
    received += a["received"].get<double>();
  }
  const double peers = static_cast<double>(metrics["agents"].size()) - 1;
  metrics["heartbeats_sent"] = sent;
  metrics["heartbeats_received"] = received;
  metrics["delivery_ratio"] = sent * peers > 0 ? received / (sent * peers) : 0.0;
}

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  const HeartbeatParams params = agent::BindModuleParams(HeartbeatTable(), context);
  return agent::ModuleHostPerUav<HeartbeatAgent>(context, Descriptor(), params, Summarise);
}

}  // namespace swarmsim::heartbeat
