// How the downward camera sits on the body.
//
// Camera axes (OpenCV): x_c image right, y_c image down, z_c optical axis.
// Mounted looking straight down with the top of the image towards the nose:
//   x_c = -y_body (right), y_c = -x_body (backwards), z_c = -z_body (down),
// body axes FLU. The mounting position is CameraParams::mount_m.
#pragma once

#include "swarmsim/core/vec.h"

namespace swarmsim::camera {

/// The rotation from camera axes to body axes (FLU); its columns are the camera
/// axes in body axes.
inline Mat3 BodyFromCamera() {
  Mat3 r;
  r << 0, -1, 0,  //
      -1, 0, 0,   //
      0, 0, -1;
  return r;
}

/// A vector in camera axes expressed in body axes (FLU).
inline Vec3 CameraToBody(const Vec3& v_cam) { return Vec3(-v_cam.y(), -v_cam.x(), -v_cam.z()); }

}  // namespace swarmsim::camera
