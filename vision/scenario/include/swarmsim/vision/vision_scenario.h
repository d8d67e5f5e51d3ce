// The scenario's pads (world.pads) and camera (engine.camera) as the vision
// libraries' types; read by the engine (which renders the pads) and by the
// landing module (which knows their surveyed positions and detects them).
#pragma once

#include <vector>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::vision {

/// The schema of `engine.camera`.
std::shared_ptr<const params::Schema> CameraSectionSchema();

/// world.pads, pad k = entry k; tag ids are given out in list order, largest
/// marker first (pad 0 two_marker: ids 0, 1; then pad 1 three_marker: 2, 3, 4).
std::vector<fiducial::PadSpec> PadsFromScenario(const scenario::Scenario& scenario);

/// engine.camera as CameraParams (validated; throws std::invalid_argument).
camera::CameraParams CameraParamsFromScenario(const scenario::Scenario& scenario);

}  // namespace swarmsim::vision
