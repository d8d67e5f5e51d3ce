// Pad layouts.
#include "swarmsim/fiducial/pad.h"

#include <stdexcept>
#include <string>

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

PadSpec SideBySidePad(int pad_id, int first_tag_id, double x_m, double y_m, double yaw_rad,
                      const std::vector<double>& sizes_m, double gap_m) {
  if (sizes_m.empty()) throw std::invalid_argument("pad " + std::to_string(pad_id) + ": no markers");
  for (std::size_t i = 1; i < sizes_m.size(); ++i) {
    if (!(sizes_m[i] < sizes_m[i - 1])) {
      throw std::invalid_argument("pad " + std::to_string(pad_id) +
                                  ": marker sizes must decrease (largest first)");
    }
  }
  PadSpec pad;
  pad.pad_id = pad_id;
  pad.x_m = x_m;
  pad.y_m = y_m;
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
    markers[k] = {first_tag_id + static_cast<int>(k), sizes_m[k], x, 0.0};
  }
  pad.markers = std::move(markers);
  return pad;
}

PadSpec TwoMarkerPad(int pad_id, double x_m, double y_m, double yaw_rad) {
  return SideBySidePad(pad_id, 2 * pad_id, x_m, y_m, yaw_rad, {kBigMarkerSizeM, kSmallMarkerSizeM},
                       0.04);
}

}  // namespace swarmsim::fiducial
