// TagDetector: apriltag_detector_t lifetime, detection, estimate_tag_pose.
#include "swarmsim/fiducial/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>
#include <apriltag/common/zarray.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "swarmsim/core/check.h"

namespace swarmsim::fiducial {
namespace {

apriltag_detector_t* Detector(void* raw) { return static_cast<apriltag_detector_t*>(raw); }

// Frees the zarray of detections on scope exit.
struct DetectionsGuard {
  zarray_t* detections;  // owned
  ~DetectionsGuard() { apriltag_detections_destroy(detections); }
};

}  // namespace

TagDetector::TagDetector(const DetectorParams& params, std::map<int, double> tag_sizes_m)
    : params_(params), tag_sizes_m_(std::move(tag_sizes_m)) {
  SWARMSIM_THROW_UNLESS(
      params.quad_decimate >= 1.0,
      "detector.quad_decimate: " + std::to_string(params.quad_decimate) + "; allowed >= 1");
  SWARMSIM_THROW_UNLESS(params.max_bits_corrected >= 0 && params.max_bits_corrected <= 3,
                        "detector.max_bits_corrected: " +
                            std::to_string(params.max_bits_corrected) + "; allowed 0..3");
  for (const auto& [id, size] : tag_sizes_m_) {
    SWARMSIM_THROW_UNLESS(size > 0.0, "tag " + std::to_string(id) +
                                          " size_m: " + std::to_string(size) + "; allowed > 0");
  }
  family_ = std::make_unique<TagFamily>(params.family);
  apriltag_detector_t* td = apriltag_detector_create();
  detector_ = td;
  apriltag_detector_add_family_bits(td, static_cast<apriltag_family_t*>(family_->Raw()),
                                    params.max_bits_corrected);
  td->nthreads = 1;
  td->quad_decimate = static_cast<float>(params.quad_decimate);
  td->quad_sigma = static_cast<float>(params.quad_sigma);
  td->refine_edges = params.refine_edges;
  td->decode_sharpening = params.decode_sharpening;
}

TagDetector::~TagDetector() { apriltag_detector_destroy(Detector(detector_)); }

std::vector<TagObservation> TagDetector::Detect(const std::uint8_t* pixels, int width, int height,
                                                int stride, const Intrinsics& intr) {
  // AprilTag does not write to the image; its struct just lacks const.
  image_u8_t im{width, height, stride, const_cast<std::uint8_t*>(pixels)};
  DetectionsGuard guard{apriltag_detector_detect(Detector(detector_), &im)};
  std::vector<TagObservation> out;
  for (int i = 0; i < zarray_size(guard.detections); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(guard.detections, i, &det);
    if (det->decision_margin < params_.min_decision_margin) continue;
    TagObservation obs;
    obs.tag_id = det->id;
    obs.hamming = det->hamming;
    obs.decision_margin = det->decision_margin;
    // AprilTag puts the centre of pixel (0, 0) at (0.5, 0.5); swarmsim (and
    // OpenCV) at (0, 0). Measured: corners +0.49/+0.51 px off without this.
    const Vec2 half_pixel = Vec2::Constant(0.5);
    for (int k = 0; k < 4; ++k) obs.corners_px[k] = Vec2(det->p[k][0], det->p[k][1]) - half_pixel;
    obs.center_px = Vec2(det->c[0], det->c[1]) - half_pixel;
    const auto size = tag_sizes_m_.find(det->id);
    if (size != tag_sizes_m_.end()) {
      // The pose works in AprilTag's pixel coordinates: shift the principal point.
      apriltag_detection_info_t info{det,     size->second,  intr.fx,
                                     intr.fy, intr.cx + 0.5, intr.cy + 0.5};
      apriltag_pose_t pose{nullptr, nullptr};
      obs.pose_error = estimate_tag_pose(&info, &pose);
      obs.has_pose = true;
      obs.size_m = size->second;
      for (int r = 0; r < 3; ++r) {
        obs.t_cam_m[r] = MATD_EL(pose.t, r, 0);
        for (int c = 0; c < 3; ++c) obs.r_cam_tag(r, c) = MATD_EL(pose.R, r, c);
      }
      // Debian's libapriltag exports only the apriltag_* / tag*_ / estimate_tag_pose
      // symbols, not matd_destroy; a matd_t is one calloc block (flexible array).
      std::free(pose.R);
      std::free(pose.t);
    }
    out.push_back(obs);
  }
  std::sort(out.begin(), out.end(), [](const TagObservation& a, const TagObservation& b) {
    if (a.tag_id != b.tag_id) return a.tag_id < b.tag_id;
    return a.center_px.x() != b.center_px.x() ? a.center_px.x() < b.center_px.x()
                                              : a.center_px.y() < b.center_px.y();
  });
  return out;
}

}  // namespace swarmsim::fiducial
