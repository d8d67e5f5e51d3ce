// Pinhole intrinsics shared by the camera (which renders with them) and the
// detector (which estimates poses with them); the fields of camera_frame_t.
#pragma once

namespace swarmsim::fiducial {

// Pinhole intrinsics. Pixel (u, v): u to the right, v down; the centre of the
// top-left pixel is (0, 0) (OpenCV convention).
struct Intrinsics {
  int width_px = 640;   // image width, pixels
  int height_px = 480;  // image height, pixels
  double fx = 0.0;      // focal length along u, pixels
  double fy = 0.0;      // focal length along v, pixels
  double cx = 0.0;      // principal point u, pixels
  double cy = 0.0;      // principal point v, pixels
};

}  // namespace swarmsim::fiducial
