#include "swarmsim/heartbeat/host.h"

#include "swarmsim/heartbeat/heartbeat_agent.h"

namespace swarmsim::heartbeat {

namespace {

// Adds swarm-wide totals to the per-agent metrics.
class HeartbeatHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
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
};

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  HeartbeatParams params = HeartbeatTable().Bind(context.module_params());
  params.uav_count = context.scenario.uav_count();
  return std::make_unique<HeartbeatHost>(
      context.options.name, agent::AgentsPerUav<HeartbeatAgent>(params.uav_count, params));
}

}  // namespace swarmsim::heartbeat
