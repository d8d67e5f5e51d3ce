// TagFamily: create/destroy apriltag families; bitmaps from codes.
#include "swarmsim/fiducial/tag_family.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>

#include <stdexcept>
#include <string>

#include "swarmsim/core/check.h"

namespace swarmsim::fiducial {
namespace {

apriltag_family_t* Family(void* raw) { return static_cast<apriltag_family_t*>(raw); }

}  // namespace

const EnumTable<FamilyId>& FamilyNames() {
  static const EnumTable<FamilyId> table{{FamilyId::kTag36h11, "tag36h11"},
                                         {FamilyId::kTagStandard41h12, "tagStandard41h12"},
                                         {FamilyId::kTagCustom48h12, "tagCustom48h12"}};
  return table;
}

TagFamily::TagFamily(FamilyId id) : id_(id) {
  switch (id) {
    case FamilyId::kTag36h11:
      family_ = tag36h11_create();
      break;
    case FamilyId::kTagStandard41h12:
      family_ = tagStandard41h12_create();
      break;
    case FamilyId::kTagCustom48h12:
      family_ = tagCustom48h12_create();
      break;
  }
  SWARMSIM_DEMAND_MSG(family_ != nullptr, "could not create tag family " + FamilyNames().Name(id));
}

TagFamily::~TagFamily() {
  switch (id_) {
    case FamilyId::kTag36h11:
      tag36h11_destroy(Family(family_));
      break;
    case FamilyId::kTagStandard41h12:
      tagStandard41h12_destroy(Family(family_));
      break;
    case FamilyId::kTagCustom48h12:
      tagCustom48h12_destroy(Family(family_));
      break;
  }
}

int TagFamily::Size() const { return static_cast<int>(Family(family_)->ncodes); }

int TagFamily::HammingDistance() const { return static_cast<int>(Family(family_)->h); }

TagBitmap TagFamily::Bitmap(int tag_id) const {
  const apriltag_family_t* f = Family(family_);
  if (tag_id < 0 || tag_id >= Size()) {
    throw std::out_of_range(FamilyNames().Name(id_) + ": tag id " + std::to_string(tag_id) +
                            "; allowed 0.." + std::to_string(Size() - 1));
  }
  const int w = f->total_width;
  TagBitmap bm;
  bm.width_cells = w;
  bm.width_at_border_cells = f->width_at_border;
  bm.pixels.assign(static_cast<std::size_t>(w * w), 0);  // everything black to start
  auto set_white = [&](int row, int col) {
    SWARMSIM_DEMAND_MSG(row >= 0 && row < w && col >= 0 && col < w,
                        FamilyNames().Name(id_) + ": bit outside the grid");
    bm.pixels[static_cast<std::size_t>(row * w + col)] = 255;
  };
  // The white ring: just outside the black border for classic families, the
  // border ring itself for families with a reversed (white) border.
  const int ring = f->width_at_border + (f->reversed_border ? 0 : 2);
  const int ring_start = (w - ring) / 2;
  for (int i = 0; i < ring; ++i) {
    const int a = ring_start + i;
    const int b = ring_start + ring - 1;
    set_white(ring_start, a);
    set_white(b, a);
    set_white(a, ring_start);
    set_white(a, b);
  }
  // Data bits: bit i (most significant first) sits at (bit_x[i], bit_y[i]),
  // measured from the corner of the border square.
  const int border_start = (w - f->width_at_border) / 2;
  const std::uint64_t code = f->codes[tag_id];
  for (std::uint32_t i = 0; i < f->nbits; ++i) {
    if ((code >> (f->nbits - 1 - i)) & 1u) {
      set_white(static_cast<std::int32_t>(f->bit_y[i]) + border_start,
                static_cast<std::int32_t>(f->bit_x[i]) + border_start);
    }
  }
  return bm;
}

}  // namespace swarmsim::fiducial
