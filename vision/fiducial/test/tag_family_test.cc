// Tag bitmaps generated from the family codes match AprilTag's own renderer;
// pad layouts use the family widths of the AprilTag structs.
#include "swarmsim/fiducial/tag_family.h"

#include <apriltag/apriltag.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "swarmsim/fiducial/pad.h"

namespace swarmsim::fiducial {
namespace {

void ExpectSameAsAprilTag(FamilyId id) {
  TagFamily fam(id);
  auto* raw = static_cast<apriltag_family_t*>(fam.Raw());
  for (int tag : {0, 1, 7, fam.Size() - 1}) {
    const TagBitmap bm = fam.Bitmap(tag);
    image_u8_t* ref = apriltag_to_image(raw, tag);
    ASSERT_EQ(ref->width, bm.width_cells);
    int differing = 0;
    for (int r = 0; r < ref->height; ++r) {
      for (int c = 0; c < ref->width; ++c) {
        differing += ref->buf[r * ref->stride + c] != bm.pixels[r * bm.width_cells + c];
      }
    }
    // image_u8_destroy is not exported by Debian's libapriltag; it frees these two.
    std::free(ref->buf);
    std::free(ref);
    EXPECT_EQ(differing, 0) << FamilyNames().Name(id) << " tag " << tag;
  }
  // Outer width of a 1 m tag = total / at_border cells.
  EXPECT_DOUBLE_EQ(MarkerOuterWidthM(id, 1.0),
                   static_cast<double>(raw->total_width) / raw->width_at_border);
}

TEST(TagFamily, BitmapsMatchAprilTagRenderer) {
  ExpectSameAsAprilTag(FamilyId::kTag36h11);
  ExpectSameAsAprilTag(FamilyId::kTagStandard41h12);
  ExpectSameAsAprilTag(FamilyId::kTagCustom48h12);
}

TEST(TagFamily, Tag36h11HasBlackBorderAndWhiteRing) {
  TagFamily fam(FamilyId::kTag36h11);
  EXPECT_EQ(fam.Size(), 587);
  EXPECT_EQ(fam.HammingDistance(), 11);
  const TagBitmap bm = fam.Bitmap(3);
  ASSERT_EQ(bm.width_cells, 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(bm.pixels[i], 255);  // outer ring white
    if (i >= 1 && i <= 8) {
      EXPECT_EQ(bm.pixels[10 + i], 0);  // border black
    }
  }
}

TEST(TagFamily, RejectsUnknownNamesAndIds) {
  EXPECT_EQ(FamilyNames().Parse("tagCustom48h12", "family"), FamilyId::kTagCustom48h12);
  try {
    FamilyNames().Parse("aruco6x6", "family");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "family: 'aruco6x6' is not one of: tag36h11, tagStandard41h12, tagCustom48h12");
  }
  TagFamily fam(FamilyId::kTag36h11);
  EXPECT_THROW(fam.Bitmap(587), std::out_of_range);
}

}  // namespace
}  // namespace swarmsim::fiducial
