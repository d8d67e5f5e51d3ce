// Landing-pad layouts: which markers a pad carries, their sizes and where
// they sit on the pad. Shared by the camera (to render the pads at their
// true pose), the detector (to turn a marker pose into a landing point) and
// the engine (to tell whether a UAV rests on a pad's board).
#pragma once

#include <vector>

#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/tag_family.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::fiducial {

/// One square marker on a pad. Pad frame: origin at the landing point, x and y
/// on the ground (x east, y north when the pad's yaw is 0), z up.
struct MarkerSpec {
  int tag_id = 0;                ///< id within the pad's family
  double size_m = 0.56;          ///< edge of the tag's detection border (AprilTag "tag size") [m]
  Vec2 offset_m = Vec2::Zero();  ///< marker centre in the pad frame [m]
};

/// A landing pad lying flat on the ground.
struct PadSpec {
  int pad_id = 0;                         ///< pad number in the scenario
  FamilyId family = FamilyId::kTag36h11;  ///< family of every marker on the pad
  Vec3 position_m = Vec3::Zero();         ///< landing point, ENU [m] (z: the pad's surface)
  double yaw_rad = 0.0;             ///< rotation of the pad frame about up, CCW from east [rad]
  double board_margin_m = 0.05;     ///< white board beyond the markers' outer rings [m]
  std::vector<MarkerSpec> markers;  ///< markers, big first; must not be empty
};

/// Marker sizes of the thesis's pad (section 8.2: 56 x 56 cm and 18 x 18 cm).
inline constexpr double kBigMarkerSizeM = 0.56;    ///< big marker [m]
inline constexpr double kSmallMarkerSizeM = 0.18;  ///< small marker [m]
/// Smallest marker of the three-marker pad (swarmsim: fits the 45 deg camera's
/// view down to z1 = 0.3 m, docs/landing.md section 10) [m].
inline constexpr double kTinyMarkerSizeM = 0.06;

/// The thesis's two-marker pad, side by side: the small marker (tag id
/// 2 * pad_id + 1) centred on the landing point `position_m` (ENU [m]), the big
/// one (tag id 2 * pad_id) beside it along the pad's -x, 4 cm of white between
/// the two outer rings. Higher id = smaller marker, as in the thesis.
PadSpec TwoMarkerPad(int pad_id, const Vec3& position_m, double yaw_rad = 0.0);

/// Markers of sizes `sizes_m` (largest first) in a row along the pad's -x, the
/// smallest centred on the landing point `position_m` (ENU [m]), `gap_m` of white
/// between neighbouring outer rings; tag ids first_tag_id, first_tag_id + 1, ...
/// (largest first, so higher id = smaller marker). TwoMarkerPad is
/// SideBySidePad(k, 2k, position, yaw, {0.56, 0.18}, 0.04). Throws
/// std::invalid_argument for no sizes or sizes not strictly decreasing.
PadSpec SideBySidePad(int pad_id, int first_tag_id, const Vec3& position_m, double yaw_rad,
                      const std::vector<double>& sizes_m, double gap_m);

/// The pads of `world.pads` (world::WorldParams::pads): pad k = entry k, laid out
/// by SideBySidePad with the entry's layout and sizes; tag ids are given out in
/// list order, largest marker first (pad 0 two_marker: ids 0, 1; then pad 1
/// three_marker: 2, 3, 4). Throws std::invalid_argument as SideBySidePad does.
std::vector<PadSpec> PadsOf(const std::vector<world::PadParams>& pads);

/// Total width of a marker including its outer ring [m] (tag36h11: size * 10 / 8).
double MarkerOuterWidthM(FamilyId family, double size_m);

/// A pad's white board: a rectangle in the pad frame.
struct PadBoard {
  Vec2 center_m = Vec2::Zero();     ///< centre, pad frame [m]
  Vec2 half_size_m = Vec2::Zero();  ///< half extents along the pad's x and y [m]
};

/// The board of `pad`: the rectangle of its markers' outer rings grown by
/// `board_margin_m` on every side.
PadBoard BoardOf(const PadSpec& pad);

/// Point `pad_xy_m` of the pad frame in ENU (x, y) [m].
Vec2 PadToWorld(const PadSpec& pad, const Vec2& pad_xy_m);

/// Whether the ENU point `xy_m` [m] lies on the pad's board (edges included).
bool OnBoard(const PadSpec& pad, const Vec2& xy_m);

}  // namespace swarmsim::fiducial
