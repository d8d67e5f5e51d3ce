// swarmsim-engine: the swarm's rigid-body physics as a co-simulation participant.
#include <cmath>

#include "engine_config_from_scenario.h"
#include "engine_participant.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/vision/vision_scenario.h"

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-engine", [](const swarmsim::cosim::ParticipantContext& context) {
        using namespace swarmsim::engine;
        EngineConfig config = EngineConfigFromScenario(context.scenario);
        std::vector<UavSpec> uavs = UavSpecsFromScenario(context.scenario);
        const auto& scenario = context.scenario;
        std::vector<swarmsim::fiducial::PadSpec> pads = swarmsim::vision::PadsFromScenario(scenario);
        std::unique_ptr<CameraPublisher> cameras;
        const YAML::Node camera = scenario.resolved["engine"]["camera"];
        if (camera["enabled"].as<bool>()) {
          const CameraTrigger trigger =
              camera["trigger"].as<std::string>() == "always" ? CameraTrigger::kAlways : CameraTrigger::kOnRequest;
          cameras = std::make_unique<CameraPublisher>(
              swarmsim::vision::CameraParamsFromScenario(scenario),
              swarmsim::camera::Scene(swarmsim::camera::GroundParams{}, pads, scenario.seed()), trigger,
              std::llround(camera["start_s"].as<double>() * 1e9), static_cast<int>(uavs.size()), scenario.seed());
        }
        return std::make_unique<EngineParticipant>(
            std::make_unique<Swarm>(config, uavs, scenario.seed()), std::move(cameras), std::move(pads));
      });
}
