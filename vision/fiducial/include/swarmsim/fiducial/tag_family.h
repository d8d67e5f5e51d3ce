// AprilTag families behind an RAII wrapper, and tag bitmaps generated from a
// family's codes and bit layout (so no marker image file is ever shipped).
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/enum_table.h"

namespace swarmsim::fiducial {

/// The AprilTag families swarmsim can render and detect.
enum class FamilyId : std::uint8_t {
  kTag36h11,          ///< classic 6x6 data, Hamming 11 (default, see docs/landing.md)
  kTagStandard41h12,  ///< AprilTag 3 standard layout, data bits outside the border
  kTagCustom48h12,    ///< AprilTag 3 layout with an empty centre (nestable)
};

/// AprilTag names of FamilyId: "tag36h11", "tagStandard41h12", "tagCustom48h12".
const EnumTable<FamilyId>& FamilyNames();

/// A square bitmap of one tag, one pixel per cell, 0 = black, 255 = white.
struct TagBitmap {
  int width_cells = 0;               ///< total width (including the outer ring), cells
  int width_at_border_cells = 0;     ///< width of the detection border (the "tag size"), cells
  std::vector<std::uint8_t> pixels;  ///< row-major, width_cells^2; row 0 is the top
};

/// Owner of one apriltag_family_t (created on construction, destroyed with it).
class TagFamily {
 public:
  /// Creates the family; never null (aborts if AprilTag cannot create it).
  explicit TagFamily(FamilyId id);
  ~TagFamily();
  TagFamily(const TagFamily&) = delete;
  TagFamily& operator=(const TagFamily&) = delete;

  /// Which family.
  FamilyId Id() const { return id_; }
  /// Number of codes (valid ids are 0 .. Size()-1).
  int Size() const;
  /// Minimum Hamming distance between two codes.
  int HammingDistance() const;
  /// The bitmap of tag `tag_id`; throws std::out_of_range outside 0 .. Size()-1.
  TagBitmap Bitmap(int tag_id) const;
  /// The underlying apriltag_family_t*, for the detector wrapper only; never null.
  void* Raw() const { return family_; }

 private:
  FamilyId id_;             // which family
  void* family_ = nullptr;  // apriltag_family_t*, owned
};

}  // namespace swarmsim::fiducial
