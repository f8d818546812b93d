#include "vakhum/surface/stl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// A tetrahedron, outward winding, float32-exact corners. Its vertices are
// numbered in the order the facets first use them, as a welding reader
// numbers them, so that a read-back mesh compares equal as a whole.
TriMesh float_exact_tetrahedron() {
  TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {0, 0.1f, 0}, {1.5, 0, 0}, {0, 0, 2.75}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {2, 1, 3}};
  return mesh;
}

// A binary STL by hand: `header` (padded to 80 bytes), facets of 9 floats,
// the count field `count` (the true count when negative), `trailing` bytes.
std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& facets,
                       long long count = -1, std::size_t trailing = 0) {
  std::string bytes(84, '\0');
  std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  store_le32(reinterpret_cast<unsigned char*>(bytes.data()) + 80,
             static_cast<std::uint32_t>(count < 0 ? static_cast<long long>(facets.size()) : count));
  for (const auto& facet : facets) {
    unsigned char record[50] = {};
    for (std::size_t k = 0; k < 9; ++k) store_le_float(record + 12 + 4 * k, facet[k]);
    bytes.append(reinterpret_cast<const char*>(record), 50);
  }
  bytes.append(trailing, '\n');
  return bytes;
}

const std::vector<std::array<float, 9>> two_facets = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};

TEST(Stl, binary_round_trip_is_bit_identical_and_keeps_facet_order) {
  const ScratchDirectory dir;
  const TriMesh mesh = float_exact_tetrahedron();
  write_stl(mesh, dir / "t.stl");
  const TriMesh back = read_stl(dir / "t.stl");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_TRUE(back.patches.empty());
  EXPECT_EQ(std::filesystem::file_size(dir / "t.stl"), 84u + 50u * 4u);
}

TEST(Stl, ascii_round_trip_gives_back_every_double_and_float) {
  const ScratchDirectory dir;
  TriMesh mesh = float_exact_tetrahedron();
  mesh.vertices[1] = {1.0 / 3.0, -2e-7, 123456.789012345};  // not float32-exact
  mesh.vertices[2] = {double(0.1f), 1e-300, -0.0};
  write_stl(mesh, dir / "t.stl", StlEncoding::ascii);
  const TriMesh back = read_stl(dir / "t.stl");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  ASSERT_EQ(back.patches.size(), 1u);
  EXPECT_EQ(back.triangle_patch, (std::vector<std::uint32_t>{0, 0, 0, 0}));
}

TEST(Stl, ascii_writes_one_solid_per_run_of_a_patch_and_reads_them_back) {
  const ScratchDirectory dir;
  TriMesh mesh = float_exact_tetrahedron();
  mesh.patches = {MeshPatch{"femur", "", "", 0}, MeshPatch{"月球", "", "", 0}};
  mesh.triangle_patch = {0, 1, 1, 0};
  write_stl(mesh, dir / "t.stl", StlEncoding::ascii);
  const TriMesh back = read_stl(dir / "t.stl");
  EXPECT_EQ(back.triangles, mesh.triangles);
  ASSERT_EQ(back.patches.size(), 3u);  // femur, 月球, femur again: the order is kept
  EXPECT_EQ(back.patches[0].name, "femur");
  EXPECT_EQ(back.patches[1].name, "月球");
  EXPECT_EQ(back.patches[2].name, "femur");
  EXPECT_EQ(back.triangle_patch, (std::vector<std::uint32_t>{0, 1, 1, 2}));
}

TEST(Stl, binary_normals_are_unit_from_the_winding_and_zero_for_a_degenerate_facet) {
  const ScratchDirectory dir;
  TriMesh mesh = float_exact_tetrahedron();
  mesh.triangles.push_back({1, 1, 2});
  write_stl(mesh, dir / "t.stl");
  const std::string bytes = read_file(dir / "t.stl");
  EXPECT_NE(bytes.substr(0, 5), "solid");  // a naive reader would take it for ASCII
  const auto normal = [&](std::size_t facet) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 84 + 50 * facet;
    return Eigen::Vector3d(load_le_float(p), load_le_float(p + 4), load_le_float(p + 8));
  };
  EXPECT_EQ(normal(0), Eigen::Vector3d(0, 0, -1));  // the base, under the apex at z = 2.75
  EXPECT_EQ(normal(1), Eigen::Vector3d(0, -1, 0));
  EXPECT_NEAR(normal(3).norm(), 1.0, 1e-6);
  EXPECT_GT(normal(3).dot(Eigen::Vector3d(1, 1, 1)), 0.0);  // outward
  EXPECT_EQ(normal(4), Eigen::Vector3d::Zero());
}

TEST(Stl, vertices_are_welded_by_exact_position_with_minus_zero_as_zero) {
  const ScratchDirectory dir;
  const auto path = dir.write("w.stl", binary_stl("weld", {{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                           {-0.0f, 0, 0, 0, 1, 0, 1, 0, 1e-7f}}));
  const TriMesh mesh = read_stl(path);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(1, 0, double(1e-7f)));
}

// 200,000 facets over a lattice of 81^3 positions, some corners -0: most
// positions recur, far apart in the file.
std::vector<std::array<float, 9>> lattice_facets() {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> step(-40, 40);
  std::vector<std::array<float, 9>> facets(200'000);
  for (auto& facet : facets) {
    for (float& c : facet) {
      const int s = step(random);
      c = s == 0 && random() % 2 ? -0.0f : 0.25f * static_cast<float>(s);
    }
  }
  return facets;
}

TEST(Stl, binary_numbers_the_vertices_in_the_order_of_their_first_corner) {
  const std::vector<std::array<float, 9>> facets = lattice_facets();
  // The oracle: one ordered map over the corners in file order, -0 as 0.
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> index_of;
  TriMesh expected;
  for (const auto& facet : facets) {
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      std::array<std::uint32_t, 3> key{};
      for (int a = 0; a < 3; ++a) key[a] = std::bit_cast<std::uint32_t>(facet[3 * k + a] + 0.0f);
      const auto [at, added] = index_of.try_emplace(key, static_cast<std::uint32_t>(expected.vertices.size()));
      if (added) expected.vertices.emplace_back(facet[3 * k] + 0.0f, facet[3 * k + 1] + 0.0f, facet[3 * k + 2] + 0.0f);
      triangle[k] = at->second;
    }
    expected.triangles.push_back(triangle);
  }
  const ScratchDirectory dir;
  const auto path = dir.write("lattice.stl", binary_stl("lattice", facets));
  const TriMesh mesh = read_stl(path);
  EXPECT_EQ(mesh.vertices, expected.vertices);
  EXPECT_EQ(mesh.triangles, expected.triangles);
}

TEST(Stl, binary_reports_the_first_bad_facet_of_the_file) {
  std::vector<std::array<float, 9>> facets = lattice_facets();
  facets[190'000][4] = std::nanf("");
  facets[100'000][8] = HUGE_VALF;  // the first in the file
  const ScratchDirectory dir;
  const auto path = dir.write("bad.stl", binary_stl("bad", facets));
  test::expect_parse_error([&] { read_stl(path); }, path.string(), 0,
                           "byte " + std::to_string(84 + 100'000 * 50 + 12 + 8 * 4) +
                               ": facet 100001, corner 3: coordinate is NaN or infinite");
}

// An ASCII STL of `facets` facets over a lattice (so that welding joins
// corners far apart), a new solid every 9,973 facets, in the spelling and
// line ending given; over 4 MiB from 20,000 facets, so that read_stl reads it
// in parts, several windows of them, on two or more threads.
std::string lattice_ascii(std::size_t facets, const char* facet_word = "facet", const char* newline = "\n") {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> step(-30, 30);
  std::string text;
  const auto line = [&](std::initializer_list<std::string_view> words) {
    for (const std::string_view word : words) text.append(word);
    text.append(newline);
  };
  line({"solid part0"});
  for (std::size_t f = 0; f < facets; ++f) {
    if (f > 0 && f % 9973 == 0) {
      line({"endsolid part", std::to_string(f / 9973 - 1)});
      line({"solid part", std::to_string(f / 9973)});
    }
    line({" ", facet_word, " normal 0 0 1"});
    line({"  outer loop"});
    for (int corner = 0; corner < 3; ++corner) {
      std::string vertex = "   vertex";
      for (int k = 0; k < 3; ++k) vertex.append(" ").append(std::to_string(0.125 * step(random))).append("00000001");
      line({vertex});
    }
    line({"  endloop"});
    line({" endfacet"});
  }
  line({"endsolid"});
  return text;
}

// read_stl with `threads` threads.
TriMesh read_stl_on(std::size_t threads, const std::filesystem::path& path) {
  set_default_thread_count(threads);
  try {
    TriMesh mesh = read_stl(path);
    set_default_thread_count(0);
    return mesh;
  } catch (...) {
    set_default_thread_count(0);
    throw;
  }
}

void expect_same_mesh(const TriMesh& a, const TriMesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_patch, b.triangle_patch);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t i = 0; i < a.patches.size(); ++i) EXPECT_EQ(a.patches[i].name, b.patches[i].name);
}

TEST(Stl, ascii_read_in_parts_gives_the_mesh_of_one_pass) {
  const ScratchDirectory dir;
  for (const char* newline : {"\n", "\r\n"}) {
    const std::string text = lattice_ascii(60'000, "facet", newline);
    ASSERT_GT(text.size(), std::size_t{12} << 20);
    const auto path = dir.write("lattice.stl", text);
    const TriMesh one_pass = read_stl_on(1, path);
    ASSERT_EQ(one_pass.triangles.size(), 60'000u);
    ASSERT_EQ(one_pass.patches.size(), 7u);
    EXPECT_EQ(one_pass.patches[6].name, "part6");
    EXPECT_LT(one_pass.vertices.size(), 61u * 61u * 61u);
    for (std::size_t threads : {2, 3, 5}) expect_same_mesh(read_stl_on(threads, path), one_pass);
  }
  // No line begins with "facet" (a writer's capitals): read in one pass.
  const auto upper = dir.write("upper.stl", lattice_ascii(45'000, "FACET"));
  expect_same_mesh(read_stl_on(2, upper), read_stl_on(1, upper));
}

TEST(Stl, ascii_read_in_parts_reports_the_first_error_with_its_line) {
  std::string text = lattice_ascii(60'000);
  // Damage the 50,000th facet's first vertex (the file's second half) and the 55,000th.
  const auto line_of = [&](std::size_t offset) { return 1 + std::count(text.begin(), text.begin() + offset, '\n'); };
  std::size_t bad = 0;
  for (std::size_t n = 0; n < 50'000; ++n) bad = text.find(" facet", bad + 1);
  bad = text.find("vertex", bad) + 7;
  text[bad] = 'x';
  const std::size_t line = line_of(bad);
  std::size_t later = bad;
  for (std::size_t n = 0; n < 5'000; ++n) later = text.find(" facet", later + 1);
  text.replace(text.find("endloop", later), 7, "endloup");
  const ScratchDirectory dir;
  const auto path = dir.write("bad.stl", text);
  for (std::size_t threads : {1, 2, 3}) {
    set_default_thread_count(threads);
    test::expect_parse_error([&] { read_stl(path); }, path.string(), line, "is not a finite number");
    set_default_thread_count(0);
  }
  // Cut short inside a facet: the end of the file where a coordinate was expected.
  const auto short_path = dir.write("short.stl", text.substr(0, bad));
  set_default_thread_count(2);
  test::expect_parse_error([&] { read_stl(short_path); }, short_path.string(), line,
                           "expected a vertex coordinate, found the end of the file");
  set_default_thread_count(0);
}

// Damage of every kind a part could meet (a byte changed, a line cut out,
// a stray facet line, an early endsolid): read in parts, each copy gives the
// mesh or the error (message and line) of one pass.
TEST(Stl, ascii_read_in_parts_agrees_with_one_pass_on_damaged_files) {
  const std::string clean = lattice_ascii(25'000);
  std::mt19937 random(5);
  const ScratchDirectory dir;
  const std::vector<std::string> insertions = {"x",         "\n", " facet normal 0 0 1\n", "endsolid\n",
                                               "endsolid a\nsolid b\n", "\nfacet", "1e999 "};
  for (int trial = 0; trial < 24; ++trial) {
    std::string text = clean;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 100)(random);
    switch (trial % 3) {
      case 0: text[at] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random)); break;
      case 1: text.erase(at, std::uniform_int_distribution<std::size_t>(1, 300)(random)); break;
      default: text.insert(at, insertions[static_cast<std::size_t>(trial / 3) % insertions.size()]); break;
    }
    const auto path = dir.write("damaged.stl", text);
    std::string one_pass_error;
    TriMesh one_pass;
    try {
      one_pass = read_stl_on(1, path);
    } catch (const ParseError& error) {
      one_pass_error = error.what();
    }
    try {
      const TriMesh in_parts = read_stl_on(2, path);
      EXPECT_EQ(one_pass_error, "") << "trial " << trial;
      expect_same_mesh(in_parts, one_pass);
    } catch (const ParseError& error) {
      EXPECT_EQ(error.what(), one_pass_error) << "trial " << trial;
    }
  }
}

TEST(Stl, binary_is_told_by_its_size_even_when_the_header_begins_with_solid) {
  const ScratchDirectory dir;
  const TriMesh mesh = read_stl(dir.write("s.stl", binary_stl("solid looks like ASCII", two_facets)));
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  // Up to 49 trailing bytes (a newline, padding) are accepted.
  EXPECT_EQ(read_stl(dir.write("t.stl", binary_stl("solid x", two_facets, -1, 1))).triangles.size(), 2u);
  EXPECT_EQ(read_stl(dir.write("u.stl", binary_stl("", two_facets, -1, 49))).triangles.size(), 2u);
  EXPECT_EQ(read_stl(dir.write("e.stl", binary_stl("", {}))).triangles.size(), 0u);
}

TEST(Stl, ascii_takes_mixed_case_crlf_several_solids_and_utf8_names) {
  const ScratchDirectory dir;
  const std::string text =
      "  solid 月球 moon\r\n"
      "facet normal 0 0 1\r\n outer loop\r\n  vertex 0 0 0\r\n  vertex 1 0 0\r\n  vertex 0 1 0\r\n endloop\r\nendfacet\r\n"
      "endsolid 月球\r\n"
      "SOLID Second\n"
      "FACET NORMAL nan nan nan\n OUTER LOOP\n VERTEX 1 0 0\n VERTEX +1.0e0 1 0\n VERTEX 0 1 0\n ENDLOOP\n ENDFACET\n"
      "ENDSOLID";
  const TriMesh mesh = read_stl(dir.write("a.stl", text));
  ASSERT_EQ(mesh.patches.size(), 2u);
  EXPECT_EQ(mesh.patches[0].name, "月球 moon");
  EXPECT_EQ(mesh.patches[1].name, "Second");
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {1, 3, 2}}));
  EXPECT_EQ(mesh.triangle_patch, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Stl, a_failed_write_leaves_nothing_behind) {
  const ScratchDirectory dir;
  TriMesh mesh = float_exact_tetrahedron();
  mesh.triangles.push_back({0, 1, 4});
  EXPECT_THROW(write_stl(mesh, dir / "bad.stl"), InputError);
  EXPECT_THROW(write_stl(mesh, dir / "bad.stl", StlEncoding::ascii), InputError);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / ""), {}), 0);
  EXPECT_THROW(read_stl(dir / "missing.stl"), std::runtime_error);
}

struct BadStl {
  const char* name;
  std::string bytes;
  std::size_t line;  // 0 for binary and whole-file errors
  const char* message_part;
};

class MalformedStl : public ::testing::TestWithParam<BadStl> {};

TEST_P(MalformedStl, gets_an_error_with_file_place_and_expectation) {
  const BadStl& m = GetParam();
  const ScratchDirectory dir;
  const auto path = dir.write("bad.stl", m.bytes);
  test::expect_parse_error([&] { read_stl(path); }, path.string(), m.line, m.message_part);
}

const std::string one_facet =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";

INSTANTIATE_TEST_SUITE_P(
    Stl, MalformedStl,
    ::testing::Values(
        BadStl{"empty_file", "", 0, "empty file"},
        BadStl{"count_claims_more_facets", binary_stl("header", two_facets, 3), 0,
                  "byte 80: as a binary STL, the count field at byte 80 says 3 facets, which need 234 bytes, but the file has 184"},
        BadStl{"count_claims_billions", binary_stl("header", two_facets, 4000000000LL), 0, "says 4000000000 facets"},
        BadStl{"too_short", "abc", 0, "too short for a binary STL"},
        BadStl{"truncated_binary_with_solid_header", binary_stl("solid x\n", two_facets, 5), 2,
                  "read as ASCII because it begins with 'solid'; as a binary STL, the count field"},
        BadStl{"nan_in_binary", binary_stl("h", {{0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}}), 0,
                  "byte 124: facet 1, corner 3: coordinate is NaN or infinite"},
        BadStl{"infinity_in_binary", binary_stl("h", {two_facets[0], {0, 0, 0, 1, 0, HUGE_VALF, 0, 0, 0}}), 0,
                  "byte 166: facet 2, corner 2"},
        BadStl{"infinity_in_ascii", one_facet + "facet normal 0 0 1\nouter loop\nvertex inf 0 0\n", 11,
                  "vertex coordinate 'inf' is not a finite number"},
        BadStl{"nan_in_ascii", "solid\nfacet normal 0 0 1 outer loop vertex 0 NaN 0", 2, "'NaN' is not a finite number"},
        BadStl{"truncated_ascii_facet", one_facet + "facet normal 0 0 1\nouter loop\nvertex 1 2 3\nvertex 1 2", 12,
                  "expected a vertex coordinate, found the end of the file"},
        BadStl{"missing_endsolid", one_facet, 9, "expected 'facet' or 'endsolid', found the end of the file"},
        BadStl{"four_corners", "solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n", 7,
                  "expected 'endloop', found 'vertex'"},
        BadStl{"not_a_number", "solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0x1 0\n", 4, "'0x1' is not a finite number"},
        BadStl{"text_after_endsolid", one_facet + "endsolid t\ngarbage\n", 10, "expected 'solid' or the end of the file, found 'garbage'"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace vakhum
