// Mounting and pinhole projection.
#include "swarmsim/camera/camera_model.h"

namespace swarmsim::camera {

Mat3 RotationFromQuat(const Quat& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

Vec3 CameraToBody(const Vec3& v) { return {-v.y(), -v.x(), -v.z()}; }

CameraPose CameraPoseOf(const CameraParams& params, const Vec3& position_m, const Quat& attitude) {
  const Mat3 r = RotationFromQuat(attitude);
  CameraPose pose;
  const double m[3] = {params.mount_x_m, params.mount_y_m, params.mount_z_m};
  const double p[3] = {position_m.x(), position_m.y(), position_m.z()};
  double c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = p[i] + r[i * 3] * m[0] + r[i * 3 + 1] * m[1] + r[i * 3 + 2] * m[2];
  pose.position_m = {c[0], c[1], c[2]};
  // Columns of world_from_camera: the camera axes in world = R_wb * (axis in body).
  const Vec3 axes[3] = {CameraToBody({1, 0, 0}), CameraToBody({0, 1, 0}), CameraToBody({0, 0, 1})};
  for (int col = 0; col < 3; ++col) {
    const double b[3] = {axes[col].x(), axes[col].y(), axes[col].z()};
    for (int row = 0; row < 3; ++row) {
      pose.world_from_camera[row * 3 + col] =
          r[row * 3] * b[0] + r[row * 3 + 1] * b[1] + r[row * 3 + 2] * b[2];
    }
  }
  return pose;
}

bool ProjectWorldPoint(const CameraPose& pose, const fiducial::Intrinsics& intr,
                       const Vec3& world_m, double* u, double* v) {
  const double d[3] = {world_m.x() - pose.position_m.x(), world_m.y() - pose.position_m.y(),
                       world_m.z() - pose.position_m.z()};
  const Mat3& r = pose.world_from_camera;
  // camera = R^T d
  const double xc = r[0] * d[0] + r[3] * d[1] + r[6] * d[2];
  const double yc = r[1] * d[0] + r[4] * d[1] + r[7] * d[2];
  const double zc = r[2] * d[0] + r[5] * d[1] + r[8] * d[2];
  if (zc <= 1e-3) return false;
  *u = intr.fx * xc / zc + intr.cx;
  *v = intr.fy * yc / zc + intr.cy;
  return true;
}

}  // namespace swarmsim::camera
