// Splitting and trimming the comma lists and dotted keys of the command line.
#include "swarmsim/core/text.h"

#include <gtest/gtest.h>

namespace swarmsim {
namespace {

TEST(Text, SplitAtKeepsEveryPieceInOrder) {
  EXPECT_EQ(SplitAt("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(SplitAt("", ','), (std::vector<std::string>{""}));
  EXPECT_EQ(SplitAt("modules.0.params", '.'), (std::vector<std::string>{"modules", "0", "params"}));
  EXPECT_EQ(SplitAt("x,", ','), (std::vector<std::string>{"x", ""}));
}

TEST(Text, TrimSpacesRemovesOnlyTheOuterSpaces) {
  EXPECT_EQ(TrimSpaces("  near miss "), "near miss");
  EXPECT_EQ(TrimSpaces("   "), "");
  EXPECT_EQ(TrimSpaces("x"), "x");
}

TEST(Text, ExcerptShowsPrintableAsciiAndCuts) {
  EXPECT_EQ(Excerpt("nr\xff\x01ows"), "nr??ows");
  EXPECT_EQ(Excerpt(std::string(30, 'a')), std::string(24, 'a') + "...");
}

TEST(Text, PlainKeysHaveNoColonAndOnlyPrintableAscii) {
  EXPECT_TRUE(IsPlainKey("spacing_m"));
  EXPECT_TRUE(IsPlainKey("two words"));
  EXPECT_FALSE(IsPlainKey(""));
  EXPECT_FALSE(IsPlainKey("colour:x"));
  EXPECT_FALSE(IsPlainKey("cou\nt"));
  EXPECT_FALSE(IsPlainKey("ra\xc3te"));
  EXPECT_FALSE(IsPlainKey(std::string(65, 'k')));
}

}  // namespace
}  // namespace swarmsim
