#include "vakhum/skeleton/x3d.h"

#include <gtest/gtest.h>

#include "animation_test_support.h"
#include "vakhum/skeleton/hanim_vrml.h"

namespace vakhum {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The numbers of a DEF'd interpolator's keyValue, in either encoding.
std::vector<double> key_values(const std::string& text, const std::string& def) {
  std::size_t at = text.find("DEF" + std::string(text.find("DEF=\"") != std::string::npos ? "=\"" : " ") + def);
  at = text.find("keyValue", at);
  at = text.find_first_of("[\"", at) + 1;
  const std::size_t end = text.find_first_of("]\"", at);
  std::string numbers = text.substr(at, end - at);
  for (char& c : numbers) c = c == ',' ? ' ' : c;
  std::vector<double> values;
  std::istringstream in(numbers);
  for (double v; in >> v;) values.push_back(v);
  return values;
}

TEST(X3d, has_the_same_humanoid_and_interpolators_as_the_h_anim_vrml) {
  const Animation animation = segment_animation(example_trial(), "walking");
  const std::string x3d = x3d_text(animation, AnimationStyle::segments);
  const std::string vrml = hanim_vrml_text(animation, AnimationStyle::segments);
  EXPECT_NE(x3d.find("<component name=\"H-Anim\" level=\"1\"/>"), std::string::npos);
  EXPECT_EQ(count(x3d, "<HAnimJoint DEF="), 8u);
  EXPECT_EQ(count(x3d, "</HAnimJoint>"), 8u);
  EXPECT_EQ(count(x3d, "<HAnimSegment DEF="), 7u);
  EXPECT_EQ(count(x3d, "containerField=\"skeleton\""), 1u);
  EXPECT_EQ(count(x3d, "<IndexedFaceSet "), 7u);
  EXPECT_NE(x3d.find("cycleInterval=\"1.73\""), std::string::npos);
  for (const char* joint : {"HumanoidRoot", "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"}) {
    for (const char* kind : {"_rotation", "_translation"}) {
      const std::string def = std::string(joint) + kind;
      const std::vector<double> from_x3d = key_values(x3d, def);
      EXPECT_EQ(from_x3d.size(), (kind == std::string("_rotation") ? 4u : 3u) * 174u) << def;
      EXPECT_EQ(from_x3d, key_values(vrml, def)) << def;
      EXPECT_EQ(count(x3d, "toNode=\"" + def + "\" toField=\"set_fraction\""), 1u) << def;
    }
  }
  EXPECT_EQ(count(x3d, "<HAnimJoint DEF=\"hanim_sacroiliac\""), 1u);
  EXPECT_EQ(x3d.find("sacroiliac_rotation"), std::string::npos);  // it moves with the root
}

}  // namespace
}  // namespace vakhum
