#include "swarmsim/core/enum_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace swarmsim {
namespace {

enum class Color { kRed, kGreen, kBlue };

const EnumTable<Color>& ColorNames() {
  static const EnumTable<Color> table{
      {Color::kRed, "red"}, {Color::kGreen, "green"}, {Color::kBlue, "blue"}};
  return table;
}

TEST(EnumTable, NamesAndValuesBothWays) {
  EXPECT_EQ(ColorNames().Name(Color::kGreen), "green");
  EXPECT_EQ(ColorNames().Find("blue"), Color::kBlue);
  EXPECT_EQ(ColorNames().Find("pink"), std::nullopt);
  EXPECT_EQ(ColorNames().Names(), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(ColorNames().Parse("red", "paint"), Color::kRed);
}

TEST(EnumTable, ParseNamesTheKeyAndEveryAllowedValue) {
  EXPECT_THAT([] { ColorNames().Parse("pink", "uavs.color"); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("uavs.color: 'pink' is not one of: red, green, blue")));
}

TEST(EnumTable, DuplicatesAreAProgrammingError) {
  EXPECT_DEATH((EnumTable<Color>{{Color::kRed, "red"}, {Color::kRed, "rouge"}}), "value");
  EXPECT_DEATH((EnumTable<Color>{{Color::kRed, "red"}, {Color::kBlue, "red"}}), "name");
}

}  // namespace
}  // namespace swarmsim
