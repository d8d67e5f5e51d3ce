// What a MUSCOP agent keeps per UAV of its swarm: positions and acknowledgements give
// back exactly what was put in, at a few bytes per UAV.
#include <gtest/gtest.h>

#include "swarmsim/muscop/position_book.h"
#include "swarmsim/muscop/uav_set.h"

namespace swarmsim::muscop {
namespace {

TEST(PositionBook, GivesBackExactlyWhatWasSet) {
  PositionBook book(5);
  EXPECT_EQ(book.known_count(), 0);
  EXPECT_FALSE(book.Get(3).has_value());
  const Vec3 from_radio = Eigen::Vector3f(12.5f, -3.25f, 30.1f).cast<double>();  // floats
  const Vec3 own(0.1, 1.0 / 3.0, 29.999999999);  // no float holds these
  book.Set(1, from_radio);
  book.Set(4, own);
  EXPECT_EQ(*book.Get(1), from_radio);
  EXPECT_EQ(*book.Get(4), own);
  EXPECT_EQ(book.known_count(), 2);
  book.Set(4, from_radio);  // a float again replaces the exact one
  EXPECT_EQ(*book.Get(4), from_radio);
  book.Set(4, own);
  EXPECT_EQ(*book.Get(4), own);
  EXPECT_EQ(book.known_count(), 2);
  EXPECT_EQ(book.size(), 5u);
}

TEST(UavSet, CountsEachUavOnce) {
  UavSet acked(1000);
  acked.insert(7);
  acked.insert(999);
  acked.insert(7);
  acked.insert(0);
  EXPECT_EQ(acked.size(), 3u);
}

}  // namespace
}  // namespace swarmsim::muscop
