// Intrinsics, camera pose and pinhole projection.
#include "swarmsim/camera/camera_model.h"

#include <cmath>

#include "swarmsim/camera/mounting.h"
#include "swarmsim/core/angles.h"

namespace swarmsim::camera {

fiducial::Intrinsics MakeIntrinsics(const CameraParams& params) {
  fiducial::Intrinsics k;
  k.width_px = params.width_px;
  k.height_px = params.height_px;
  k.fx = (params.width_px / 2.0) / std::tan(DegToRad(params.hfov_deg) / 2.0);
  k.fy = k.fx;
  k.cx = (params.width_px - 1) / 2.0;
  k.cy = (params.height_px - 1) / 2.0;
  return k;
}

CameraPose CameraPoseOf(const CameraParams& params, const Vec3& position_m, const Quat& attitude) {
  const Mat3 world_from_body = attitude.toRotationMatrix();
  return {position_m + world_from_body * params.mount_m, world_from_body * BodyFromCamera()};
}

std::optional<Vec2> ProjectWorldPoint(const CameraPose& pose, const fiducial::Intrinsics& intr,
                                      const Vec3& world_m) {
  const Vec3 c = pose.world_from_camera.transpose() * (world_m - pose.position_m);
  if (c.z() <= 1e-3) return std::nullopt;
  return Vec2(intr.fx * c.x() / c.z() + intr.cx, intr.fy * c.y() / c.z() + intr.cy);
}

}  // namespace swarmsim::camera
