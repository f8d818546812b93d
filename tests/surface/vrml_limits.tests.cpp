// The instanced size of a VRML scene (issue 13, §1): DEF/USE and Inline
// make a scene graph that a small file can multiply without bound. A 1.5 KB
// file whose levels each USE the previous one twice was refused, but only
// after 86 s and 4 GB of expansion; its size is now counted on the graph
// before anything is expanded.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "../test_support/scratch.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {

// One triangle: 3 points and 4 coordIndex entries, 7 elements.
const std::string triangle =
    "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }";

struct Bomb {
  std::string text;
  std::vector<std::size_t> second_use_lines;  ///< [k]: the line of level k's second USE (k >= 1)
};

// `levels` levels of `node_type`, level k USEing level k - 1 twice (the
// second USE on a line of its own), all DEF'd in a Switch that shows none of
// them; then the last level USEd once, which draws 2^levels copies.
Bomb use_bomb(int levels, const std::string& node_type) {
  Bomb bomb;
  bomb.text = "#VRML V2.0 utf8\nSwitch { whichChoice -1 choice [\nDEF L0 " + node_type + " { children [ " + triangle + " ] }\n";
  std::size_t line = 4;  // of level 1
  bomb.second_use_lines.push_back(0);
  for (int k = 1; k <= levels; ++k) {
    // (std::string first: GCC 12 warns falsely, -Wrestrict, on "L" + std::to_string.)
    const std::string below = std::string("L").append(std::to_string(k - 1));
    bomb.text += std::string("DEF L").append(std::to_string(k)) + " " + node_type + " { " +
                 (node_type == "Transform" ? "translation 1 0 0 " : "") + "children [ USE " + below + "\n  USE " + below + " ] }\n";
    bomb.second_use_lines.push_back(line + 1);
    line += 2;
  }
  bomb.text += "] }\nUSE L" + std::to_string(levels) + "\n";
  return bomb;
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

TEST(VrmlLimits, a_use_bomb_is_refused_at_the_use_that_passes_the_limit_before_anything_is_expanded) {
  const ScratchDirectory dir;
  // Under Transforms every copy has points of its own: level k draws
  // 7 * 2^k elements; 7 * 2^25 is the first above 2^27.
  const Bomb bomb = use_bomb(30, "Transform");  // 2 KB
  const auto path = dir.write("bomb.wrl", bomb.text);
  const auto begin = std::chrono::steady_clock::now();
  try {
    read_vrml(path);
    FAIL() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), bomb.second_use_lines[25]) << e.what();
    EXPECT_NE(std::string(e.what()).find("USE Transform 'L24' brings the scene to more than 134217728 vertices and face indices"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(seconds_since(begin), 1.0);  // the expansion took 86 s and 4 GB
}

TEST(VrmlLimits, under_groups_shared_points_count_once_and_the_faces_still_multiply) {
  const ScratchDirectory dir;
  // Under Groups the copies share one transform, hence one set of points
  // (coordinate_offset), but each adds its 4 face indices: 3 + 4 * 2^k
  // passes 2^27 at k = 25 (4 * 2^25 = 2^27 exactly).
  const Bomb bomb = use_bomb(40, "Group");
  const auto path = dir.write("groups.wrl", bomb.text);
  const auto begin = std::chrono::steady_clock::now();
  try {
    read_vrml(path);
    FAIL() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), bomb.second_use_lines[25]) << e.what();
  }
  EXPECT_LT(seconds_since(begin), 1.0);
  // 16 levels, 65536 triangles, are read: instancing itself is no problem.
  const TriMesh mesh = read_vrml(dir.write("fine.wrl", use_bomb(16, "Group").text));
  EXPECT_EQ(mesh.triangles.size(), std::size_t{1} << 16);
  EXPECT_EQ(mesh.vertices.size(), 3u);
}

TEST(VrmlLimits, an_inline_bomb_is_refused_at_the_inline_that_passes_the_limit_each_file_read_once) {
  const ScratchDirectory dir;
  // f0 holds the triangle; f<k> inlines f<k-1> twice, under a translation.
  dir.write("f0.wrl", "#VRML V2.0 utf8\n" + triangle + "\n");
  for (int k = 1; k <= 30; ++k) {
    const std::string below = std::string("f").append(std::to_string(k - 1)).append(".wrl");
    dir.write(std::string("f").append(std::to_string(k)).append(".wrl"), "#VRML V2.0 utf8\nInline { url \"" + below +
                                                   "\" }\nTransform { translation 1 0 0 children Inline { url \"" + below + "\" } }\n");
  }
  const auto begin = std::chrono::steady_clock::now();
  try {
    read_vrml(dir / "f30.wrl");
    FAIL() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), (dir / "f25.wrl").string()) << e.what();
    EXPECT_EQ(e.line(), 3u) << e.what();  // its second Inline, in the Transform
    EXPECT_NE(std::string(e.what()).find("more than 134217728 vertices and face indices"), std::string::npos) << e.what();
  }
  EXPECT_LT(seconds_since(begin), 1.0);
}

TEST(VrmlLimits, switch_and_lod_count_only_what_they_draw) {
  const ScratchDirectory dir;
  // The bomb's top level behind a Switch that shows nothing, or as a LOD
  // level that is not the first, draws nothing and is no reason to refuse.
  std::string text = use_bomb(30, "Transform").text;
  text.erase(text.rfind("USE L30"));
  text += "Switch { whichChoice -1 choice [ USE L30 ] }\nLOD { level [ " + triangle + " USE L30 ] }\n";
  const TriMesh mesh = read_vrml(dir.write("hidden.wrl", text));
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

}  // namespace
}  // namespace vakhum
