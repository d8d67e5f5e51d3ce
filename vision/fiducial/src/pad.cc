// Pad layouts, the pads of world.pads, pad boards.
#include "swarmsim/fiducial/pad.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "swarmsim/core/angles.h"
#include "swarmsim/core/check.h"

namespace swarmsim::fiducial {
namespace {

// (total width, width at border) in cells of each family; checked against the
// AprilTag structs in tag_family_test.
void FamilyWidths(FamilyId family, int* total, int* at_border) {
  switch (family) {
    case FamilyId::kTag36h11:
      *total = 10;
      *at_border = 8;
      return;
    case FamilyId::kTagStandard41h12:
      *total = 9;
      *at_border = 5;
      return;
    case FamilyId::kTagCustom48h12:
      *total = 10;
      *at_border = 6;
      return;
  }
}

}  // namespace

double MarkerOuterWidthM(FamilyId family, double size_m) {
  int total = 0;
  int at_border = 0;
  FamilyWidths(family, &total, &at_border);
  return size_m * total / at_border;
}

PadSpec SideBySidePad(int pad_id, int first_tag_id, const Vec3& position_m, double yaw_rad,
                      const std::vector<double>& sizes_m, double gap_m) {
  const std::string where = "pad " + std::to_string(pad_id);
  SWARMSIM_THROW_UNLESS(!sizes_m.empty(), where + ": no markers");
  for (std::size_t i = 1; i < sizes_m.size(); ++i) {
    SWARMSIM_THROW_UNLESS(sizes_m[i] < sizes_m[i - 1],
                          where + ": marker sizes must decrease (largest first)");
  }
  PadSpec pad;
  pad.pad_id = pad_id;
  pad.position_m = position_m;
  pad.yaw_rad = yaw_rad;
  // From the smallest (at the landing point) outwards along -x.
  const std::size_t n = sizes_m.size();
  std::vector<MarkerSpec> markers(n);
  double x = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    if (k + 1 < n) {
      x -= MarkerOuterWidthM(pad.family, sizes_m[k + 1]) / 2.0 + gap_m +
           MarkerOuterWidthM(pad.family, sizes_m[k]) / 2.0;
    }
    markers[k] = {first_tag_id + static_cast<int>(k), sizes_m[k], Vec2(x, 0.0)};
  }
  pad.markers = std::move(markers);
  return pad;
}

PadSpec TwoMarkerPad(int pad_id, const Vec3& position_m, double yaw_rad) {
  return SideBySidePad(pad_id, 2 * pad_id, position_m, yaw_rad,
                       {kBigMarkerSizeM, kSmallMarkerSizeM}, 0.04);
}

std::vector<PadSpec> PadsOf(const std::vector<world::PadParams>& pads) {
  std::vector<PadSpec> out;
  out.reserve(pads.size());
  int next_tag = 0;
  for (const world::PadParams& p : pads) {
    std::vector<double> sizes = {p.big_size_m, p.small_size_m};
    if (p.layout == world::PadLayout::kThreeMarker) sizes.push_back(p.tiny_size_m);
    out.push_back(SideBySidePad(static_cast<int>(out.size()), next_tag, Vec3(p.x_m, p.y_m, p.z_m),
                                DegToRad(p.heading_deg), sizes, p.gap_m));
    next_tag += static_cast<int>(sizes.size());
  }
  return out;
}

PadBoard BoardOf(const PadSpec& pad) {
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const MarkerSpec& m : pad.markers) {
    const double half = MarkerOuterWidthM(pad.family, m.size_m) / 2.0;
    lo = lo.cwiseMin(m.offset_m - Vec2::Constant(half));
    hi = hi.cwiseMax(m.offset_m + Vec2::Constant(half));
  }
  return {(lo + hi) / 2.0, (hi - lo) / 2.0 + Vec2::Constant(pad.board_margin_m)};
}

Vec2 PadToWorld(const PadSpec& pad, const Vec2& pad_xy_m) {
  return pad.position_m.head<2>() + Eigen::Rotation2Dd(pad.yaw_rad) * pad_xy_m;
}

bool OnBoard(const PadSpec& pad, const Vec2& xy_m) {
  const PadBoard board = BoardOf(pad);
  const Vec2 in_pad = Eigen::Rotation2Dd(-pad.yaw_rad) * (xy_m - pad.position_m.head<2>());
  return ((in_pad - board.center_m).cwiseAbs().array() <= board.half_size_m.array()).all();
}

}  // namespace swarmsim::fiducial
