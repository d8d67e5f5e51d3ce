// Where the camera is and what it sees: the mounting convention and the
// pinhole projection of world points.
//
// Camera axes (OpenCV): x_c image right, y_c image down, z_c optical axis.
// Mounted looking straight down with the top of the image towards the nose:
//   x_c = -y_body (right), y_c = -x_body (backwards), z_c = -z_body (down).
#pragma once

#include <array>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"

namespace swarmsim::camera {

// A row-major 3x3 rotation matrix.
using Mat3 = std::array<double, 9>;

// Rotation of a unit quaternion (body -> world) as a matrix.
Mat3 RotationFromQuat(const Quat& q);

// A vector in camera axes expressed in body axes (FLU).
Vec3 CameraToBody(const Vec3& v_cam);

// Pose of the camera in the world.
struct CameraPose {
  Vec3 position_m = Vec3::Zero();  // camera centre, ENU, m
  Mat3 world_from_camera{};        // rotation camera axes -> ENU
};

// Camera pose of a body at `position_m` (ENU, m) with `attitude` (body -> ENU).
CameraPose CameraPoseOf(const CameraParams& params, const Vec3& position_m, const Quat& attitude);

// Pinhole projection of a world point; false (u, v untouched) if the point is
// not in front of the camera (depth <= 1 mm). u, v in pixels, may lie outside the image.
bool ProjectWorldPoint(const CameraPose& pose, const fiducial::Intrinsics& intr,
                       const Vec3& world_m, double* u, double* v);

}  // namespace swarmsim::camera
