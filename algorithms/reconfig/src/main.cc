// swarmsim-reconfig: the mid-air reconfiguration (thesis §7.1) as a participant process.
#include <cmath>
#include <numbers>

#include "reconfig_agent.h"
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace {

using namespace swarmsim;

// Adds the master's plan and stage times, and how many UAVs finished, to the module's metrics.
class ReconfigHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
    int finished = 0;
    for (const auto& a : metrics["agents"]) {
      if (a.contains("plan")) {
        for (const char* key :
             {"plan", "stage_s", "targets_s", "total_s", "trigger_s", "command_sent_s"})
          metrics[key] = a[key];
      }
      finished += a["finished"].get<bool>();
    }
    metrics["uavs_finished"] = finished;
  }
};

reconfig::ReconfigAgentParams ParamsOf(const cosim::ParticipantContext& context) {
  const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
  reconfig::ReconfigAgentParams params;
  params.uav_count = context.scenario.uav_count();
  params.shape = formation::ParseShape(p["shape"].as<std::string>());
  params.spacing_m = p["spacing_m"].as<double>();
  params.heading_rad = p["heading_deg"].as<double>() * std::numbers::pi / 180.0;
  params.plan.approach = reconfig::ParseApproach(p["approach"].as<std::string>());
  params.plan.sectors = p["sectors"].as<int>();
  params.plan.sector_offset_m = p["sector_offset_m"].as<double>();
  params.plan.seed = context.scenario.seed();
  params.speed_mps = p["speed_mps"].as<double>();
  params.vertical_speed_mps = p["vertical_speed_mps"].as<double>();
  params.arrival_tolerance_m = p["arrival_tolerance_m"].as<double>();
  params.collision_distance_m = p["collision_distance_m"].as<double>();
  params.beacon_period_ns = std::llround(p["beacon_period_ms"].as<double>() * 1e6);
  params.trigger_ns = std::llround(p["trigger_time_s"].as<double>() * 1e9);
  params.trigger_on_command = p["trigger"].as<std::string>() == "command";
  params.next_module = p["next_module"].as<std::string>();
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::ParticipantMain(
      argc, argv, "swarmsim-reconfig", [](const cosim::ParticipantContext& context) {
        const reconfig::ReconfigAgentParams params = ParamsOf(context);
        std::vector<std::unique_ptr<agent::Agent>> agents;
        for (int i = 0; i < params.uav_count; ++i)
          agents.push_back(std::make_unique<reconfig::ReconfigAgent>(params));
        std::vector<std::string> bus_commands;
        if (params.trigger_on_command) bus_commands = {"reconfigure"};
        return std::make_unique<ReconfigHost>(context.options.name, std::move(agents), false,
                                              std::move(bus_commands));
      });
}
