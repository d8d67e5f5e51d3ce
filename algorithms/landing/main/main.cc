// swarmsim-landing: vision landing (thesis ch. 8) as a participant process,
// one LandingModuleAgent per UAV on its own camera frames.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "landing_module_agent.h"
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/camera/camera_params.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/world/world_params.h"

namespace {

using namespace swarmsim;

// Adds swarm-wide landing figures to the module's metrics.
class LandingHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
    int landed = 0, aborted = 0, longest_gap = 0;
    double time_sum = 0.0;
    int timed = 0;
    for (const auto& a : metrics["agents"]) {
      landed += a["landed"].get<bool>();
      aborted += a["aborted"].get<bool>();
      longest_gap = std::max(longest_gap, a["longest_gap_frames"].get<int>());
      if (!a["landing_time_s"].is_null()) time_sum += a["landing_time_s"].get<double>(), ++timed;
    }
    metrics["uavs_landed"] = landed;
    metrics["aborts"] = aborted;
    metrics["longest_gap_frames"] = longest_gap;
    metrics["mean_landing_time_s"] =
        timed > 0 ? nlohmann::json(time_sum / timed) : nlohmann::json(nullptr);
  }
};

landing::Strategy ParseStrategy(const std::string& s) {
  return s == "gps"      ? landing::Strategy::kGpsOnly
         : s == "static" ? landing::Strategy::kStatic
                         : landing::Strategy::kAdaptive;
}

landing::LandingModuleParams ParamsOf(const cosim::ParticipantContext& context) {
  const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
  landing::LandingModuleParams params;
  params.strategy = ParseStrategy(p["strategy"].as<std::string>());
  params.start_on_ground = p["start"].as<std::string>() == "ground";
  params.altitude_m = p["altitude_m"].as<double>();
  params.speed_mps = p["speed_mps"].as<double>();
  params.detector.quad_decimate = p["quad_decimate"].as<double>();
  params.low_quad_decimate = p["low_quad_decimate"].as<double>();
  params.low_below_m = p["low_below_m"].as<double>();
  params.view_tan_half_short = camera::TanHalfShortFov(
      camera::CameraTable().Bind(context.scenario.resolved["engine"]["camera"]).camera);
  params.trace_frames = p["trace_frames"].as<bool>();
  landing::LandingParams& l = params.landing;
  l.z1_m = p["z1_m"].as<double>();
  l.z2_m = p["z2_m"].as<double>();
  l.alpha_high_deg = p["alpha_high_deg"].as<double>();
  l.alpha_low_deg = p["alpha_low_deg"].as<double>();
  l.v1 = p["v1"].as<double>();
  l.v2 = p["v2"].as<double>();
  l.v3 = p["v3"].as<double>();
  l.abort_after_s = p["abort_after_s"].as<double>();
  l.horizontal_full_scale_m_s = p["horizontal_full_scale_mps"].as<double>();
  l.vertical_full_scale_m_s = p["vertical_full_scale_mps"].as<double>();
  l.handover_below_m = p["handover_below_m"].as<double>();
  l.handover_radius_m = p["handover_radius_m"].as<double>();
  params.pads = fiducial::PadsOf(world::WorldTable().Bind(context.scenario.resolved["world"]).pads);
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::ParticipantMain(
      argc, argv, "swarmsim-landing", [](const cosim::ParticipantContext& context) {
        auto shared = std::make_shared<const landing::LandingModuleParams>(ParamsOf(context));
        const landing::LandingModuleParams& params = *shared;
        const YAML::Node p = context.scenario.resolved["modules"][context.module_index]["params"];
        const int fixed_pad = p["pad"].as<int>();
        const int uavs = context.scenario.uav_count();
        const int pads = static_cast<int>(params.pads.size());
        if (pads == 0)
          throw std::invalid_argument(
              "landing: world.pads is empty; the UAVs have nowhere to land");
        if (fixed_pad >= pads) {
          throw std::invalid_argument("landing: params.pad " + std::to_string(fixed_pad) +
                                      " but world.pads has " + std::to_string(pads));
        }
        if (fixed_pad < 0 && uavs > pads) {
          throw std::invalid_argument("landing: " + std::to_string(uavs) +
                                      " UAVs land on pads 0.." + std::to_string(uavs - 1) +
                                      " but world.pads has " + std::to_string(pads) +
                                      " (add pads or set params.pad)");
        }
        const bool camera = context.scenario.resolved["engine"]["camera"]["enabled"].as<bool>();
        if (params.strategy != landing::Strategy::kGpsOnly && !camera) {
          throw std::invalid_argument("landing: strategy " + p["strategy"].as<std::string>() +
                                      " needs engine.camera.enabled: true");
        }
        std::vector<std::unique_ptr<agent::Agent>> agents;
        for (int i = 0; i < uavs; ++i) {
          agents.push_back(std::make_unique<landing::LandingModuleAgent>(
              shared, fixed_pad >= 0 ? fixed_pad : i));
        }
        return std::make_unique<LandingHost>(context.options.name, std::move(agents), camera);
      });
}
