// AprilTag detection and per-tag pose behind an RAII wrapper (the only
// apriltag_detector_t in swarmsim). Single-threaded, so deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"
#include "swarmsim/fiducial/tag_family.h"

namespace swarmsim::fiducial {

// Detector parameters (AprilTag's own knobs; defaults tuned in docs/landing.md).
struct DetectorParams {
  FamilyId family = FamilyId::kTag36h11;  // family to look for
  double quad_decimate = 1.0;       // >1 detects quads on a decimated image (faster, shorter range)
  double quad_sigma = 0.0;          // Gaussian blur before quad detection, pixels (0 = none)
  bool refine_edges = true;         // snap quad edges to strong gradients
  double decode_sharpening = 0.25;  // sharpening of the decoded image
  int max_bits_corrected = 2;       // Hamming errors the decoder may correct (0..3)
  double min_decision_margin = 15.0;  // detections with a lower margin are dropped
};

// One detected tag. Pixel coordinates as in intrinsics.h (centre of the top-left
// pixel at (0, 0)); camera frame (OpenCV): x right, y down, z along the optical axis.
struct TagObservation {
  int tag_id = -1;                    // decoded id
  int hamming = 0;                    // bit errors corrected
  double decision_margin = 0.0;       // decoding quality (AprilTag)
  std::array<Vec2, 4> corners_px{};   // corners (u, v), AprilTag's order, pixels
  Vec2 center_px = Vec2::Zero();      // centre (u, v), pixels
  bool has_pose = false;              // false when the tag's size is unknown
  double size_m = 0.0;                // tag size used for the pose, m
  Vec3 t_cam_m = Vec3::Zero();        // tag centre in the camera frame, m
  Mat3 r_cam_tag = Mat3::Identity();  // rotation tag -> camera
  double pose_error = 0.0;            // AprilTag's object-space residual, m^2
};

// Owner of an apriltag_detector_t with one family added.
class TagDetector {
 public:
  // Creates the detector; `tag_sizes_m` maps tag id -> size for the pose (tags
  // not in it are reported without pose). Throws std::invalid_argument on bad params.
  TagDetector(const DetectorParams& params, std::map<int, double> tag_sizes_m);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // Detects the tags in an 8-bit grey image (row-major, `stride` bytes per row;
  // not modified) and estimates each pose with `intr`. Sorted by tag id.
  std::vector<TagObservation> Detect(const std::uint8_t* pixels, int width, int height, int stride,
                                     const Intrinsics& intr);

  // The parameters in use.
  const DetectorParams& Params() const { return params_; }

 private:
  DetectorParams params_;              // parameters
  std::map<int, double> tag_sizes_m_;  // tag id -> size, m
  std::unique_ptr<TagFamily> family_;  // the family (outlives the detector)
  void* detector_ = nullptr;           // apriltag_detector_t*, owned
};

}  // namespace swarmsim::fiducial
