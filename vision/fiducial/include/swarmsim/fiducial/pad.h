// Landing-pad layouts: which markers a pad carries, their sizes and where
// they sit on the pad. Shared by the camera (to render the pads at their
// true pose) and the detector (to turn a marker pose into a landing point).
#pragma once

#include <vector>

#include "swarmsim/fiducial/tag_family.h"

namespace swarmsim::fiducial {

// One square marker on a pad. Pad frame: origin at the landing point, x and y
// on the ground (x east, y north when the pad's yaw is 0), z up.
struct MarkerSpec {
  int tag_id = 0;           // id within the pad's family
  double size_m = 0.56;     // edge of the tag's detection border (AprilTag "tag size"), m
  double offset_x_m = 0.0;  // marker centre in the pad frame, x, m
  double offset_y_m = 0.0;  // marker centre in the pad frame, y, m
};

// A landing pad lying flat on the ground.
struct PadSpec {
  int pad_id = 0;                         // pad number in the scenario
  FamilyId family = FamilyId::kTag36h11;  // family of every marker on the pad
  double x_m = 0.0;                       // landing point, ENU east, m
  double y_m = 0.0;                       // landing point, ENU north, m
  double z_m = 0.0;                       // height of the pad surface, m
  double yaw_rad = 0.0;             // rotation of the pad frame about up, rad (ENU, from +x CCW)
  double board_margin_m = 0.05;     // white board beyond the markers' outer rings, m
  std::vector<MarkerSpec> markers;  // markers, big first; must not be empty
};

// Marker sizes of the thesis's pad (section 8.2: 56 x 56 cm and 18 x 18 cm).
inline constexpr double kBigMarkerSizeM = 0.56;    // big marker, m
inline constexpr double kSmallMarkerSizeM = 0.18;  // small marker, m

// The thesis's two-marker pad, side by side: the small marker (tag id
// 2 * pad_id + 1) centred on the landing point, the big one (tag id
// 2 * pad_id) beside it along the pad's -x, 4 cm of white between the two
// outer rings. Higher id = smaller marker, as in the thesis.
PadSpec TwoMarkerPad(int pad_id, double x_m, double y_m, double yaw_rad = 0.0);

// Smallest marker of the three-marker pad (swarmsim: fits the 45 deg camera's
// view down to z1 = 0.3 m, docs/landing.md section 8), m.
inline constexpr double kTinyMarkerSizeM = 0.06;

// Markers of sizes `sizes_m` (largest first) in a row along the pad's -x, the
// smallest centred on the landing point, `gap_m` of white between neighbouring
// outer rings; tag ids first_tag_id, first_tag_id + 1, ... (largest first, so
// higher id = smaller marker). TwoMarkerPad is SideBySidePad(k, 2k, x, y, yaw,
// {0.56, 0.18}, 0.04). Throws std::invalid_argument for no sizes or sizes not
// strictly decreasing.
PadSpec SideBySidePad(int pad_id, int first_tag_id, double x_m, double y_m, double yaw_rad,
                      const std::vector<double>& sizes_m, double gap_m);

// Total width of a marker including its outer ring, m (tag36h11: size * 10 / 8).
double MarkerOuterWidthM(FamilyId family, double size_m);

}  // namespace swarmsim::fiducial
