// The engine model of a resolved scenario (swarmsim/engine/participant.h).
#include <cmath>

#include "camera_publisher.h"
#include "engine_config_from_scenario.h"
#include "engine_participant.h"
#include "swarmsim/engine/participant.h"
#include "swarmsim/vision/vision_scenario.h"

namespace swarmsim::engine {

std::unique_ptr<cosim::Model> MakeEngineModel(const scenario::Scenario& scenario) {
  EngineConfig config = EngineConfigFromScenario(scenario);
  std::vector<UavSpec> uavs = UavSpecsFromScenario(scenario);
  std::vector<swarmsim::fiducial::PadSpec> pads = swarmsim::vision::PadsFromScenario(scenario);
  std::unique_ptr<CameraPublisher> cameras;
  const YAML::Node camera = scenario.resolved["engine"]["camera"];
  if (camera["enabled"].as<bool>()) {
    const CameraTrigger trigger = camera["trigger"].as<std::string>() == "always"
                                      ? CameraTrigger::kAlways
                                      : CameraTrigger::kOnRequest;
    cameras = std::make_unique<CameraPublisher>(
        swarmsim::vision::CameraParamsFromScenario(scenario),
        swarmsim::camera::Scene(swarmsim::camera::GroundParams{}, pads, scenario.seed()), trigger,
        std::llround(camera["start_s"].as<double>() * 1e9), static_cast<int>(uavs.size()),
        scenario.seed());
  }
  return std::make_unique<EngineParticipant>(std::make_unique<Swarm>(config, uavs, scenario.seed()),
                                             std::move(cameras), std::move(pads));
}

}  // namespace swarmsim::engine
