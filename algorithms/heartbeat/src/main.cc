// swarmsim-heartbeat: the quick-start module as a participant process.
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/heartbeat/heartbeat_agent.h"

namespace {

using swarmsim::heartbeat::HeartbeatAgent;
using swarmsim::heartbeat::HeartbeatParams;

// Adds swarm-wide totals to the per-agent metrics.
class HeartbeatHost : public swarmsim::agent::AgentHost {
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

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-heartbeat", [](const swarmsim::cosim::ParticipantContext& context) {
        const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
        HeartbeatParams params;
        params.takeoff_altitude_m = p["takeoff_altitude_m"].as<double>();
        params.period_ns = static_cast<std::int64_t>(p["period_ms"].as<double>() * 1e6);
        params.payload_bytes = p["payload_bytes"].as<int>();
        params.hover_ns = static_cast<std::int64_t>(p["hover_s"].as<double>() * 1e9);
        params.uav_count = context.scenario.uav_count();
        std::vector<std::unique_ptr<swarmsim::agent::Agent>> agents;
        for (int i = 0; i < params.uav_count; ++i) agents.push_back(std::make_unique<HeartbeatAgent>(params));
        return std::make_unique<HeartbeatHost>(context.options.name, std::move(agents));
      });
}
