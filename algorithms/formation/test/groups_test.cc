#include "swarmsim/formation/groups.h"

#include <gtest/gtest.h>

namespace swarmsim::formation {
namespace {

// The thesis's split-up formation: 13 UAVs, a centre UAV and groups 125 m away.
TEST(GroupedFormation, CentreAloneAndGroupsEvenlyAroundIt) {
  for (int groups : {2, 3, 4}) {
    const FormationParams p{
        .shape = Shape::kMatrix, .count = 13, .min_distance_m = 10, .altitude_m = 30};
    const std::vector<Vec3> v = MakeGroupedFormation(p, groups, 125);
    ASSERT_EQ(v.size(), 13u);
    EXPECT_EQ(v[0].x(), 0.0);
    EXPECT_EQ(v[0].y(), 0.0);
    EXPECT_EQ(v[0].z(), 30.0);
    const int size = 12 / groups;
    for (int g = 0; g < groups; ++g) {
      const std::size_t first = 1 + static_cast<std::size_t>(g * size);
      EXPECT_NEAR((v[first] - v[0]).norm(), 125.0, 1e-9) << groups << " groups, group " << g;
      for (int k = 0; k < size; ++k) {
        const Vec3& m = v[first + static_cast<std::size_t>(k)];
        EXPECT_EQ(m.z(), 30.0);
        EXPECT_LT((m - v[0]).norm(), 140.0);     // the centre hears every member
        EXPECT_LT((m - v[first]).norm(), 15.0);  // a compact group
      }
    }
    // Members of different groups are far apart (more than 150 m).
    for (std::size_t i = 1; i < v.size(); ++i) {
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        if ((i - 1) / static_cast<std::size_t>(size) != (j - 1) / static_cast<std::size_t>(size)) {
          EXPECT_GT((v[i] - v[j]).norm(), 150.0) << groups << " groups: " << i << ", " << j;
        }
      }
    }
  }
}

TEST(GroupedFormation, UnevenGroupsTakeTheExtraUavsFirst) {
  const FormationParams p{.shape = Shape::kLinear, .count = 8, .min_distance_m = 10};
  const std::vector<Vec3> v = MakeGroupedFormation(p, 3, 100);  // 7 members: 3, 2, 2
  ASSERT_EQ(v.size(), 8u);
  EXPECT_NEAR(v[1].x(), 100.0, 1e-9);  // group 0 along +x (heading 0), radial line
  EXPECT_NEAR(v[2].x(), 90.0, 1e-9);
  EXPECT_NEAR(v[3].x(), 110.0, 1e-9);
  EXPECT_NEAR((v[4] - v[0]).norm(), 100.0, 1e-9);  // group 1 starts at index 4
}

TEST(GroupedFormation, OneGroupAtNoDistanceIsThePlainFormation) {
  const FormationParams p{
      .shape = Shape::kMatrix, .count = 9, .min_distance_m = 20, .altitude_m = 30};
  const std::vector<Vec3> plain = MakeFormation(p);
  const std::vector<Vec3> grouped = MakeGroupedFormation(p, 1, 0.0);
  ASSERT_EQ(plain.size(), grouped.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ((plain[i] - grouped[i]).norm(), 0.0);
}

TEST(GroupedFormation, BadGroupingsAreRefusedWithTheReason) {
  const FormationParams p{.shape = Shape::kMatrix, .count = 13, .min_distance_m = 10};
  EXPECT_THROW(MakeGroupedFormation(p, 0, 100), std::invalid_argument);
  EXPECT_THROW(MakeGroupedFormation(p, 13, 100), std::invalid_argument);
  try {
    MakeGroupedFormation(p, 4, 5);
    FAIL() << "groups 5 m from the centre overlap";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("air_group_distance_m is too small"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarmsim::formation
