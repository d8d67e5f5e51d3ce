// Landing-pad detection: AprilTag markers found in a camera frame, each
// turned into the position of its pad's landing point relative to the UAV.
// Library only (no LCM); the landing agent feeds it camera_frame_t images.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/fiducial/tag_detector.h"

namespace swarmsim::landing {

// One marker of a known pad seen in a frame.
struct MarkerFix {
  int pad_id = -1;                   // pad the marker belongs to
  int tag_id = -1;                   // AprilTag id
  double size_m = 0.0;               // marker size, m
  Vec3 marker_cam_m = Vec3::Zero();  // marker centre in camera axes (x right, y down, z optical), m
  Vec3 marker_body_m = Vec3::Zero();         // marker centre in body axes (FLU), m
  Vec3 landing_point_body_m = Vec3::Zero();  // the pad's landing point in body axes (FLU), m
  double decision_margin = 0.0;              // AprilTag decoding quality
  double pose_error = 0.0;                   // AprilTag object-space residual, m^2
};

// Detects the markers of a pad catalogue.
class PadDetector {
 public:
  // `pads`: every pad the UAV may land on (ids must be unique across pads, one
  // family for all of them, which `params.family` must match); throws
  // std::invalid_argument otherwise.
  PadDetector(const fiducial::DetectorParams& params, const std::vector<fiducial::PadSpec>& pads);

  // Markers of known pads in an 8-bit grey image (width*height, row-major).
  // Tags not in the catalogue are ignored. Sorted by tag id.
  std::vector<MarkerFix> Detect(const std::uint8_t* pixels, const fiducial::Intrinsics& intr);

 private:
  // Where a tag sits: its pad and its offset on the pad.
  struct Entry {
    int pad_id;                   // pad id
    fiducial::MarkerSpec marker;  // the marker
  };
  std::vector<std::pair<int, Entry>> catalogue_;  // tag id -> entry, sorted by tag id
  fiducial::TagDetector detector_;                // the AprilTag detector
};

// Index into `fixes` of the smallest marker of pad `pad_id` (-1: any pad)
// (Algorithm 8.1 line 11: highest id = smallest marker on the thesis's pad;
// ties: highest tag id); -1 if there is none.
int SelectSmallestMarker(const std::vector<MarkerFix>& fixes, int pad_id);

}  // namespace swarmsim::landing
