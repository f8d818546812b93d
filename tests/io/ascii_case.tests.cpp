#include "vakhum/io/ascii_case.h"

#include <gtest/gtest.h>

namespace vakhum {
namespace {

TEST(AsciiCase, LowersOnlyAsciiLetters) {
  EXPECT_EQ(ascii_lower("Subject006_FEMUR_R"), "subject006_femur_r");
  EXPECT_EQ(ascii_lower("@[`{"), "@[`{");  // the neighbours of A-Z and a-z
  EXPECT_EQ(ascii_lower("F\xC3\x89MUR"), "f\xC3\x89mur");  // UTF-8 bytes pass unchanged
  EXPECT_EQ(ascii_lower(""), "");
}

TEST(AsciiCase, LowerExtensionKeepsTheDotAndOnlyTheLastSuffix) {
  EXPECT_EQ(lower_extension("DATA/FEMUR_R.STL"), ".stl");
  EXPECT_EQ(lower_extension("tibia.WRL.GZ"), ".gz");
  EXPECT_EQ(lower_extension("README"), "");
  EXPECT_EQ(lower_extension(".hidden"), "");
}

}  // namespace
}  // namespace vakhum
