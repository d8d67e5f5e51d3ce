// PadDetector: tag poses -> landing points in body axes.
#include "swarmsim/landing/pad_detector.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "swarmsim/camera/mounting.h"
#include "swarmsim/core/check.h"

namespace swarmsim::landing {
namespace {

std::map<int, double> Sizes(const std::vector<fiducial::PadSpec>& pads) {
  std::map<int, double> sizes;
  for (const auto& pad : pads) {
    for (const auto& m : pad.markers) sizes[m.tag_id] = m.size_m;
  }
  return sizes;
}

}  // namespace

PadDetector::PadDetector(const fiducial::DetectorParams& params,
                         const std::vector<fiducial::PadSpec>& pads)
    : detector_(params, Sizes(pads)) {
  std::map<int, Entry> by_id;
  for (const auto& pad : pads) {
    const std::string where = "pad " + std::to_string(pad.pad_id);
    SWARMSIM_THROW_UNLESS(pad.family == params.family,
                          where + ": family " + fiducial::FamilyNames().Name(pad.family) +
                              "; allowed: the detector's family " +
                              fiducial::FamilyNames().Name(params.family));
    for (const auto& m : pad.markers) {
      const bool first_use = by_id.emplace(m.tag_id, Entry{pad.pad_id, m}).second;
      SWARMSIM_THROW_UNLESS(first_use, where + ": tag " + std::to_string(m.tag_id) +
                                           " used twice; allowed: each tag once");
    }
  }
  catalogue_.assign(by_id.begin(), by_id.end());
}

std::vector<MarkerFix> PadDetector::Detect(const std::uint8_t* pixels,
                                           const fiducial::Intrinsics& intr) {
  std::vector<MarkerFix> fixes;
  for (const fiducial::TagObservation& obs :
       detector_.Detect(pixels, intr.width_px, intr.height_px, intr.width_px, intr)) {
    const auto it = std::lower_bound(catalogue_.begin(), catalogue_.end(), obs.tag_id,
                                     [](const auto& e, int id) { return e.first < id; });
    if (it == catalogue_.end() || it->first != obs.tag_id || !obs.has_pose) continue;
    const Entry& e = it->second;
    MarkerFix fix;
    fix.pad_id = e.pad_id;
    fix.tag_id = obs.tag_id;
    fix.size_m = obs.size_m;
    fix.decision_margin = obs.decision_margin;
    fix.pose_error = obs.pose_error;
    fix.marker_cam_m = obs.t_cam_m;
    fix.marker_body_m = camera::CameraToBody(fix.marker_cam_m);
    // Landing point = marker centre - offset, the offset taken along the
    // marker's own axes. AprilTag's tag frame: x right, y down on the printed
    // tag, i.e. pad +x and pad -y.
    const Vec3 offset_tag(-e.marker.offset_m.x(), e.marker.offset_m.y(), 0.0);
    fix.landing_point_body_m = camera::CameraToBody(fix.marker_cam_m + obs.r_cam_tag * offset_tag);
    fixes.push_back(fix);
  }
  return fixes;
}

int SelectSmallestMarker(const std::vector<MarkerFix>& fixes, int pad_id) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(fixes.size()); ++i) {
    if (pad_id >= 0 && fixes[i].pad_id != pad_id) continue;
    if (best < 0 || fixes[i].size_m < fixes[best].size_m ||
        (fixes[i].size_m == fixes[best].size_m && fixes[i].tag_id > fixes[best].tag_id)) {
      best = i;
    }
  }
  return best;
}

}  // namespace swarmsim::landing
