#include "swarmsim/landing/host.h"

#include <algorithm>

#include "swarmsim/agent/module_host.h"
#include "swarmsim/camera/camera_params.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/landing/descriptor.h"
#include "swarmsim/landing/landing_module_agent.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::landing {

namespace {

// Adds swarm-wide landing figures to the per-agent metrics.
void Summarise(nlohmann::json& metrics) {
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

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  auto setup = std::make_shared<LandingSetup>();
  setup->params = LandingModuleTable().Bind(context.module_params());
  setup->pads = fiducial::PadsOf(world::WorldTable().Bind(context.scenario.resolved["world"]).pads);
  const camera::CameraSection camera =
      camera::CameraTable().Bind(context.scenario.resolved["engine"]["camera"]);
  setup->tan_half_short_fov = camera::TanHalfShortFov(camera.camera);
  const int fixed_pad = setup->params.pad;
  std::vector<std::unique_ptr<agent::Agent>> agents;
  for (int i = 0; i < context.scenario.uav_count(); ++i) {
    agents.push_back(std::make_unique<LandingModuleAgent>(setup, fixed_pad >= 0 ? fixed_pad : i));
  }
  return agent::ModuleHost(context, Descriptor(), std::move(agents), Summarise, camera.enabled);
}

}  // namespace swarmsim::landing
