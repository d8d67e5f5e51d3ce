// Pad layouts.
#include "swarmsim/fiducial/pad.h"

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

PadSpec TwoMarkerPad(int pad_id, double x_m, double y_m, double yaw_rad) {
  PadSpec pad;
  pad.pad_id = pad_id;
  pad.x_m = x_m;
  pad.y_m = y_m;
  pad.yaw_rad = yaw_rad;
  const double gap_m = 0.04;
  const double big_half = MarkerOuterWidthM(pad.family, kBigMarkerSizeM) / 2.0;
  const double small_half = MarkerOuterWidthM(pad.family, kSmallMarkerSizeM) / 2.0;
  pad.markers.push_back({2 * pad_id, kBigMarkerSizeM, -(big_half + gap_m + small_half), 0.0});
  pad.markers.push_back({2 * pad_id + 1, kSmallMarkerSizeM, 0.0, 0.0});
  return pad;
}

}  // namespace swarmsim::fiducial
