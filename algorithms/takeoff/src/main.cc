// swarmsim-takeoff: the distributed take-off (thesis ch. 5) as a participant process.
#include <numbers>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"
#include "takeoff_agent.h"

namespace {

using namespace swarmsim;

// Adds the master's plan figures to the module's metrics.
class TakeoffHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
    int in_slot = 0;
    for (const auto& a : metrics["agents"]) {
      if (a.contains("plan")) metrics["plan"] = a["plan"];
      in_slot += a["in_slot_s"].get<double>() >= 0;
    }
    metrics["uavs_in_slot"] = in_slot;
  }
};

takeoff::TakeoffAgentParams ParamsOf(const cosim::ParticipantContext& context) {
  const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
  takeoff::TakeoffAgentParams params;
  params.uav_count = context.scenario.uav_count();
  params.air.shape = formation::ParseShape(p["air_shape"].as<std::string>());
  params.air.min_distance_m = p["air_spacing_m"].as<double>();
  params.air.altitude_m = p["altitude_m"].as<double>();
  params.air.heading_rad = p["heading_deg"].as<double>() * std::numbers::pi / 180.0;
  params.air_groups = p["air_groups"].as<int>();
  params.air_group_distance_m =
      params.air_groups > 1 ? p["air_group_distance_m"].as<double>() : 0.0;
  params.air.seed = context.scenario.seed();
  params.assignment = assignment::ParseMethod(p["assignment"].as<std::string>());
  params.plan.procedure = takeoff::ParseProcedure(p["procedure"].as<std::string>());
  params.plan.detector.detector = takeoff::ParseDetector(p["detector"].as<std::string>());
  params.plan.detector.safety_m = p["safety_m"].as<double>();
  params.plan.detector.granularity_m = p["granularity_m"].as<double>();
  params.plan.detector.search_range_m = p["search_range_m"].as<double>();
  params.plan.batching = takeoff::ParseBatchMethod(p["batching"].as<std::string>());
  params.plan.path.sa1_height_m = p["sa1_height_m"].as<double>();
  params.plan.path.sa2_below_slot_m = p["sa2_below_slot_m"].as<double>();
  params.speed_mps = p["speed_mps"].as<double>();
  params.beacon_period_ns = std::llround(p["beacon_period_ms"].as<double>() * 1e6);
  params.discovery_timeout_ns = std::llround(p["discovery_timeout_s"].as<double>() * 1e9);
  params.next_module = p["next_module"].as<std::string>();
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::ParticipantMain(argc, argv, "swarmsim-takeoff", [](const cosim::ParticipantContext& context) {
    const takeoff::TakeoffAgentParams params = ParamsOf(context);
    std::vector<std::unique_ptr<agent::Agent>> agents;
    for (int i = 0; i < params.uav_count; ++i) agents.push_back(std::make_unique<takeoff::TakeoffAgent>(params));
    return std::make_unique<TakeoffHost>(context.options.name, std::move(agents));
  });
}
