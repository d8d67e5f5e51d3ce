// Where the camera is and what it sees: the intrinsics of the camera, the camera
// pose of a body and the pinhole projection of world points (mounting: mounting.h).
#pragma once

#include <optional>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"

namespace swarmsim::camera {

/// Intrinsics of `params`: fx = fy = (width/2) / tan(hfov/2), principal point at
/// the image centre ((width-1)/2, (height-1)/2).
fiducial::Intrinsics MakeIntrinsics(const CameraParams& params);

/// Pose of the camera in the world.
struct CameraPose {
  Vec3 position_m = Vec3::Zero();             ///< camera centre, ENU [m]
  Mat3 world_from_camera = Mat3::Identity();  ///< rotation camera axes -> ENU
};

/// Camera pose of a body at `position_m` (ENU [m]) with `attitude` (body -> ENU).
CameraPose CameraPoseOf(const CameraParams& params, const Vec3& position_m, const Quat& attitude);

/// Pinhole projection (u, v) [pixels] of the world point `world_m` (ENU [m]); may lie
/// outside the image; none if the point is not in front of the camera (depth <= 1 mm).
std::optional<Vec2> ProjectWorldPoint(const CameraPose& pose, const fiducial::Intrinsics& intr,
                                      const Vec3& world_m);

}  // namespace swarmsim::camera
