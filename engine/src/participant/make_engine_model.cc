// The engine model of a resolved scenario (swarmsim/engine/participant.h).
#include "camera_publisher.h"
#include "engine_config_from_scenario.h"
#include "engine_participant.h"
#include "swarmsim/camera/camera_params.h"
#include "swarmsim/engine/participant.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::engine {

std::unique_ptr<cosim::Model> MakeEngineModel(const scenario::Scenario& scenario) {
  EngineConfig config = EngineConfigFromScenario(scenario);
  std::vector<UavSpec> uavs = UavSpecsFromScenario(scenario);
  std::vector<fiducial::PadSpec> pads =
      fiducial::PadsOf(world::WorldTable().Bind(scenario.resolved["world"]).pads);
  const camera::CameraSection camera =
      camera::CameraTable().Bind(scenario.resolved["engine"]["camera"]);
  std::unique_ptr<CameraPublisher> cameras;
  if (camera.enabled) {
    cameras = std::make_unique<CameraPublisher>(
        camera, camera::Scene(camera::GroundParams{}, pads, scenario.seed()),
        static_cast<int>(uavs.size()), scenario.seed());
  }
  return std::make_unique<EngineParticipant>(std::make_unique<Swarm>(config, uavs, scenario.seed()),
                                             std::move(cameras), std::move(pads));
}

}  // namespace swarmsim::engine
