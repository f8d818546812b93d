#include "vakhum/skeleton/bake.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

/// A tetrahedron of size `size` around `centre`, in the reference posture.
PosedBone tetrahedron(const std::string& name, const std::string& segment, const Eigen::Vector3d& centre,
                      double size) {
  PosedBone bone{name, segment, {}};
  bone.mesh.vertices = {centre + Eigen::Vector3d(0, 0, 0) * size, centre + Eigen::Vector3d(1, 0, 0) * size,
                        centre + Eigen::Vector3d(0, 1, 0) * size, centre + Eigen::Vector3d(0, 0, 1) * size};
  bone.mesh.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return bone;
}

std::vector<PosedBone> two_bones() {
  return {tetrahedron("femur_r", "RTH", Eigen::Vector3d(-40.0, -700.0, 90.0), 30.0),
          tetrahedron("tibia_r", "RSH", Eigen::Vector3d(-30.0, -1000.0, 95.0), 25.0)};
}

template <typename T>
T load(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

/// The largest |value - Eq. 4| of the float64 frames from `offset` on (Eq. 5 by segment_motion).
double worst_float64_error(const std::string& bytes, std::size_t offset, const Trial& trial,
                           const std::vector<PosedBone>& bones, std::size_t frames) {
  double worst = 0.0;
  for (std::size_t n = 0; n < frames; ++n) {
    for (const PosedBone& bone : bones) {
      const RigidTransform motion = segment_motion(trial, bone.segment, n);  // Eq. 5
      for (const Eigen::Vector3d& q : bone.mesh.vertices) {
        const Eigen::Vector3d expected = motion(q);  // Eq. 4
        for (int i = 0; i < 3; ++i) {
          worst = std::max(worst, std::abs(load<double>(bytes, offset) - expected[i]));
          offset += 8;
        }
      }
    }
  }
  return worst;
}

TEST(BakeVertices, float64_file_holds_the_header_the_triangles_and_eq_4_at_every_frame) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = two_bones();
  std::size_t last_done = 0, last_total = 0;
  const BakeSummary summary = bake_vertices(trial, bones, folder / "walk.bake", BakeFormat::binary_float64,
                                            [&](std::size_t done, std::size_t total) {
                                              EXPECT_GE(done, last_done);
                                              last_done = done;
                                              last_total = total;
                                            });
  EXPECT_EQ(summary.frames, 174u);
  EXPECT_EQ(summary.interval, 0.01);
  EXPECT_EQ(summary.bones, 2u);
  EXPECT_EQ(summary.vertices, 8u);
  EXPECT_EQ(summary.triangles, 8u);
  EXPECT_EQ(last_done, 174u);
  EXPECT_EQ(last_total, 174u);

  const std::string bytes = read_file(folder / "walk.bake");
  EXPECT_EQ(summary.bytes, bytes.size());
  const std::size_t header_end = bytes.find('\n');
  ASSERT_NE(header_end, std::string::npos);
  EXPECT_EQ((header_end + 1) % 64, 0u) << "the header line is padded to a multiple of 64 bytes";
  const std::string header = bytes.substr(0, header_end);
  for (const char* field : {"\"format\":\"vakhum-bake\"", "\"version\":1", "\"frames\":174", "\"interval\":0.01",
                            "\"dtype\":\"float64le\"", "\"units\":\"mm\"",
                            "\"layout\":\"frame-major: for each frame, for each bone, vertices x3\"",
                            "{\"name\":\"femur_r\",\"segment\":\"RTH\",\"vertices\":4,\"triangles\":4}",
                            "{\"name\":\"tibia_r\",\"segment\":\"RSH\",\"vertices\":4,\"triangles\":4}"}) {
    EXPECT_NE(header.find(field), std::string::npos) << field << " in " << header;
  }
  std::size_t offset = header_end + 1;
  for (const PosedBone& bone : bones) {
    for (const auto& triangle : bone.mesh.triangles) {
      for (std::uint32_t corner : triangle) {
        EXPECT_EQ(load<std::uint32_t>(bytes, offset), corner);
        offset += 4;
      }
    }
  }
  ASSERT_EQ(bytes.size(), offset + 174 * 8 * 3 * sizeof(double));
  EXPECT_LT(worst_float64_error(bytes, offset, trial, bones, 174), 1e-9);
}

TEST(BakeVertices, float32_file_holds_the_positions_rounded_to_float) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = two_bones();
  bake_vertices(trial, bones, folder / "walk.bake", BakeFormat::binary_float64);
  bake_vertices(trial, bones, folder / "walk32.bake", BakeFormat::binary_float32);
  const std::string wide = read_file(folder / "walk.bake");
  const std::string narrow = read_file(folder / "walk32.bake");
  const std::size_t wide_data = wide.size() - 174 * 24 * sizeof(double);
  const std::size_t narrow_data = narrow.size() - 174 * 24 * sizeof(float);
  EXPECT_NE(narrow.substr(0, narrow.find('\n')).find("\"dtype\":\"float32le\""), std::string::npos);
  for (std::size_t i = 0; i < 174 * 24; ++i) {
    ASSERT_EQ(load<float>(narrow, narrow_data + 4 * i), static_cast<float>(load<double>(wide, wide_data + 8 * i)))
        << "value " << i;
  }
}

TEST(BakeVertices, numpy_reads_the_file_with_the_snippet_of_docs_bake_format) {
  if (!test::python_has("numpy")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no numpy (Debian python3-numpy)");
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = two_bones();
  bake_vertices(trial, bones, folder / "walk.bake", BakeFormat::binary_float32);
  const Eigen::Vector3d expected = segment_motion(trial, "RSH", 99)(bones[1].mesh.vertices[2]);
  // The reading code of docs/bake-format.md.
  const std::string script = R"(import json
import numpy as np

def read_bake(path):
    with open(path, "rb") as f:
        header = json.loads(f.readline())
        assert header["format"] == "vakhum-bake" and header["version"] == 1
        dtype = np.dtype("<f4" if header["dtype"] == "float32le" else "<f8")
        triangles = {}
        for bone in header["bones"]:
            triangles[bone["name"]] = np.fromfile(f, "<u4", 3 * bone["triangles"]).reshape(-1, 3)
        offset = f.tell()
    vertices = sum(bone["vertices"] for bone in header["bones"])
    frames = np.memmap(path, dtype, "r", offset, (header["frames"], vertices, 3))
    first = np.cumsum([0] + [bone["vertices"] for bone in header["bones"]])
    positions = {bone["name"]: frames[:, first[i]:first[i + 1]] for i, bone in enumerate(header["bones"])}
    return header, triangles, positions

header, triangles, positions = read_bake(")" +
                             (folder / "walk.bake").string() + R"(")
print(header["frames"], triangles["tibia_r"][3].tolist(), *positions["tibia_r"][99, 2].tolist())
)";
  bool ok = false;
  const std::string out = test::run_python(folder, script, ok);
  ASSERT_TRUE(ok) << out;
  std::istringstream values(out);
  std::size_t frames = 0;
  std::string triangle;
  values >> frames;
  std::getline(values, triangle, ']');
  EXPECT_EQ(frames, 174u);
  EXPECT_EQ(triangle, " [1, 2, 3");
  for (int i = 0; i < 3; ++i) {
    double v = 0.0;
    values >> v;
    EXPECT_EQ(v, static_cast<double>(static_cast<float>(expected[i])));
  }
}

TEST(BakeVertices, vtk_series_is_a_pvd_collection_of_one_vtp_per_frame_that_vtk_reads) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = two_bones();
  const std::filesystem::path out = folder / "walk_bake";
  bake_vertices(trial, bones, out, BakeFormat::vtk_series);
  ASSERT_TRUE(std::filesystem::exists(out / "walk_bake.pvd"));
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) files += entry.path().extension() == ".vtp";
  EXPECT_EQ(files, 174u);
  const std::string collection = read_file(out / "walk_bake.pvd");
  EXPECT_NE(collection.find("<DataSet timestep=\"1.73\" group=\"\" part=\"0\" file=\"frame_000174.vtp\"/>"),
            std::string::npos);
  EXPECT_NE(collection.find("0 = femur_r (RTH) 1 = tibia_r (RSH)"), std::string::npos);

  // Baking again replaces the earlier bake; nothing temporary is left.
  bake_vertices(trial, bones, out, BakeFormat::vtk_series);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) entries += entry.exists();
  EXPECT_EQ(entries, 1u);

  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (Debian python3-vtk9)");
  const Eigen::Vector3d expected = segment_motion(trial, "RTH", 150)(bones[0].mesh.vertices[3]);
  const std::string script = R"(import vtk
import xml.etree.ElementTree as ET
root = ET.parse(")" + (out / "walk_bake.pvd").string() + R"(").getroot()
files = [d.get("file") for d in root.iter("DataSet")]
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(")" + out.string() + R"(/" + files[150])
r.Update()
p = r.GetOutput()
bone = p.GetCellData().GetArray("bone")
print(len(files), p.GetNumberOfPoints(), p.GetNumberOfPolys(), int(bone.GetValue(7)), *p.GetPoint(3))
)";
  bool ok = false;
  const std::string printed = test::run_python(folder, script, ok);
  ASSERT_TRUE(ok) << printed;
  std::istringstream values(printed);
  std::size_t frames = 0, points = 0, polys = 0, bone_of_last = 0;
  values >> frames >> points >> polys >> bone_of_last;
  EXPECT_EQ(frames, 174u);
  EXPECT_EQ(points, 8u);
  EXPECT_EQ(polys, 8u);
  EXPECT_EQ(bone_of_last, 1u);
  for (int i = 0; i < 3; ++i) {
    double v = 0.0;
    values >> v;
    EXPECT_EQ(v, static_cast<double>(static_cast<float>(expected[i])));
  }
}

TEST(BakeVertices, vtk_series_refuses_to_replace_a_folder_that_is_not_a_bake) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  std::filesystem::create_directory(folder / "photos");
  write_file_atomically(folder / "photos" / "keep.txt", "mine");
  EXPECT_THROW(bake_vertices(example_trial(), two_bones(), folder / "photos", BakeFormat::vtk_series),
               std::runtime_error);
  EXPECT_EQ(read_file(folder / "photos" / "keep.txt"), "mine");
}

struct BadBake {
  const char* name;
  std::vector<PosedBone> bones;
  bool drop_left_thigh;
  bool shorten_right_shank;
  const char* message;
};

class BakeVerticesRefuses : public ::testing::TestWithParam<BadBake> {};

TEST_P(BakeVerticesRefuses, bad_input_with_a_clear_message_and_writes_nothing) {
  const BadBake& c = GetParam();
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  Trial trial = example_trial();
  if (c.drop_left_thigh) {
    std::erase_if(trial.records, [](const PgdRecord& r) {
      const auto* dof = std::get_if<DofRecord>(&r);
      return dof != nullptr && dof->segment == "LTH";
    });
  }
  if (c.shorten_right_shank) {
    for (PgdRecord& r : trial.records) {
      if (auto* dof = std::get_if<DofRecord>(&r); dof != nullptr && dof->segment == "RSH") dof->rows.resize(6 * 100);
    }
  }
  for (BakeFormat format : {BakeFormat::binary_float32, BakeFormat::vtk_series}) {
    try {
      bake_vertices(trial, c.bones, folder / "out", format);
      FAIL() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << error.what();
    }
    EXPECT_TRUE(std::filesystem::is_empty(folder)) << "nothing is written";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BakeVerticesRefuses,
    ::testing::Values(
        BadBake{"no_bones", {}, false, false, "bake: no bone to bake"},
        BadBake{"missing_segment",
                {tetrahedron("femur_r", "RTH", Eigen::Vector3d::Zero(), 1.0),
                 tetrahedron("femur_l", "LTH", Eigen::Vector3d::Zero(), 1.0)},
                true, false,
                "bone femur_l follows segment LTH: segment LTH (left thigh): the trial has no DOF record (!DOFLTH)"},
        BadBake{"unknown_segment",
                {tetrahedron("patella_r", "RPA", Eigen::Vector3d::Zero(), 1.0)},
                false, false, "bone patella_r follows segment RPA:"},
        BadBake{"frame_counts_differ",
                {tetrahedron("femur_r", "RTH", Eigen::Vector3d::Zero(), 1.0),
                 tetrahedron("tibia_r", "RSH", Eigen::Vector3d::Zero(), 1.0)},
                false, true,
                "bone tibia_r follows segment RSH, whose DOF record has 100 frames 0.01 s apart; segment RTH has 174 "
                "frames 0.01 s apart"}),
    [](const ::testing::TestParamInfo<BadBake>& param) { return std::string(param.param.name); });

/// A femur-sized bone: `count` points spread over a 460 mm shaft 50 mm wide
/// (pseudo-random, fixed), hanging below the hip in the reference posture.
PosedBone long_bone(std::size_t count) {
  PosedBone bone{"femur_r", "RTH", {}};
  std::uint32_t state = 12345;
  const auto unit = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  for (std::size_t i = 0; i < count; ++i) {
    bone.mesh.vertices.emplace_back(-80 + 50 * unit(), -1200 + 460 * unit(), 60 + 50 * unit());
  }
  for (std::uint32_t i = 0; i + 2 < count; i += 3) bone.mesh.triangles.push_back({{i, i + 1, i + 2}});
  return bone;
}

TEST(BakeVertices, int16_file_is_half_of_float32_and_every_vertex_within_its_bound_of_eq_4) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = {long_bone(3000),
                                        tetrahedron("tibia_r", "RSH", Eigen::Vector3d(-30.0, -1000.0, 95.0), 25.0)};
  const BakeSummary summary = bake_vertices(trial, bones, folder / "walk.bake", BakeFormat::binary_int16);
  const std::string bytes = read_file(folder / "walk.bake");
  EXPECT_EQ(summary.bytes, bytes.size());
  const std::size_t header_end = bytes.find('\n');
  ASSERT_NE(header_end, std::string::npos);
  EXPECT_EQ((header_end + 1) % 64, 0u);
  const auto header = nlohmann::json::parse(bytes.substr(0, header_end));
  EXPECT_EQ(header["dtype"], "int16le");
  EXPECT_LE(header["max_error_mm"].get<double>(), 0.01);
  const std::size_t vertices = 3004, frames = 174;
  std::size_t offset = header_end + 1 + 12 * (1000 + 4);
  const std::size_t frame_bytes = 2 * 24 + 6 * vertices;
  ASSERT_EQ(bytes.size(), offset + frames * frame_bytes);
  EXPECT_LE(frame_bytes, 12 * vertices / 2 + 48) << "half the bytes of a float32 frame, and the two centres";

  // Decoded as docs/bake-format.md says, against Eq. 4-5 in float64.
  std::vector<double> worst(bones.size(), 0.0);
  for (std::size_t n = 0; n < frames; ++n) {
    const std::size_t centres = offset;
    offset += 24 * bones.size();
    for (std::size_t b = 0; b < bones.size(); ++b) {
      const RigidTransform motion = segment_motion(trial, bones[b].segment, n);  // Eq. 5
      const Eigen::Vector3d centre(load<double>(bytes, centres + 24 * b), load<double>(bytes, centres + 24 * b + 8),
                                   load<double>(bytes, centres + 24 * b + 16));
      const double scale = header["bones"][b]["scale"].get<double>();
      for (const Eigen::Vector3d& q : bones[b].mesh.vertices) {
        Eigen::Vector3d decoded;
        for (int i = 0; i < 3; ++i) {
          decoded[i] = centre[i] + scale * load<std::int16_t>(bytes, offset);
          offset += 2;
        }
        worst[b] = std::max(worst[b], (decoded - motion(q)).norm());  // Eq. 4
      }
    }
  }
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const double bound = header["bones"][b]["max_error_mm"].get<double>();
    EXPECT_LE(worst[b], bound) << bones[b].name;
    EXPECT_LE(bound, 0.01) << bones[b].name;
  }
  // The femur's scale: its 460 mm shaft is about 233 mm from the middle of
  // its box, so a unit is about 233 / 32767 mm and the worst rounding is
  // close to the bound (not a float rounding far below it).
  EXPECT_NEAR(header["bones"][0]["scale"].get<double>(), 233.0 / 32767, 2.0 / 32767);
  EXPECT_GT(worst[0], 0.5 * header["bones"][0]["max_error_mm"].get<double>());
}

TEST(BakeVertices, a_frame_larger_than_a_block_is_written_in_runs_of_vertices_that_join_up) {
  // 100,000 vertices: a float64 frame of 2.4 MB is cut into 3 blocks, an
  // int16 one (0.6 MB) is one block; the trial is cut to 3 frames.
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  Trial trial = example_trial();
  for (PgdRecord& r : trial.records) {
    if (auto* dof = std::get_if<DofRecord>(&r)) dof->rows.resize(6 * 3);
  }
  const std::vector<PosedBone> bones = {long_bone(100000), two_bones()[1]};
  const BakeSummary summary = bake_vertices(trial, bones, folder / "walk.bake", BakeFormat::binary_float64);
  ASSERT_EQ(summary.frames, 3u);
  const std::string bytes = read_file(folder / "walk.bake");
  const std::size_t offset = bytes.find('\n') + 1 + 12 * (33333 + 4);
  ASSERT_EQ(bytes.size(), offset + 3 * 100004 * 24);
  EXPECT_LT(worst_float64_error(bytes, offset, trial, bones, 3), 1e-9);
}

TEST(BakeVertices, numpy_reads_the_int16_file_with_the_snippet_of_docs_bake_format) {
  if (!test::python_has("numpy")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no numpy (Debian python3-numpy)");
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  const Trial trial = example_trial();
  const std::vector<PosedBone> bones = {long_bone(300), two_bones()[1]};
  bake_vertices(trial, bones, folder / "walk_int16.bake", BakeFormat::binary_int16);
  // The reading code of docs/bake-format.md.
  const std::string script = R"(import json
import numpy as np

def read_bake_int16(path):
    with open(path, "rb") as f:
        header = json.loads(f.readline())
        assert header["format"] == "vakhum-bake" and header["dtype"] == "int16le"
        f.seek(12 * sum(bone["triangles"] for bone in header["bones"]), 1)
        offset = f.tell()
    bones = header["bones"]
    frame = np.dtype([("centres", "<f8", (len(bones), 3)), ("k", "<i2", (sum(b["vertices"] for b in bones), 3))])
    frames = np.memmap(path, frame, "r", offset, (header["frames"],))
    first = np.cumsum([0] + [b["vertices"] for b in bones])

    def positions(name, n):  # bone `name` at frame n (0-based): (vertices, 3), mm
        b = [bone["name"] for bone in bones].index(name)
        return frames[n]["centres"][b] + bones[b]["scale"] * frames[n]["k"][first[b]:first[b + 1]]
    return header, positions

header, positions = read_bake_int16(")" +
                             (folder / "walk_int16.bake").string() + R"(")
np.set_printoptions(precision=17)
for name in ("femur_r", "tibia_r"):
    print(*positions(name, 99).ravel().tolist())
)";
  bool ok = false;
  const std::string out = test::run_python(folder, script, ok);
  ASSERT_TRUE(ok) << out;
  std::istringstream lines(out);
  for (const PosedBone& bone : bones) {
    std::string line;
    std::getline(lines, line);
    std::istringstream values(line);
    const RigidTransform motion = segment_motion(trial, bone.segment, 99);  // Eq. 5
    for (const Eigen::Vector3d& q : bone.mesh.vertices) {
      Eigen::Vector3d decoded;
      values >> decoded.x() >> decoded.y() >> decoded.z();
      ASSERT_TRUE(values) << bone.name;
      EXPECT_LE((decoded - motion(q)).norm(), bake_int16_max_error) << bone.name;  // Eq. 4
    }
  }
}

TEST(BakeVertices, int16_refuses_a_bone_too_large_for_its_bound_and_writes_nothing) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  // Vertices up to 433 mm from the middle of the box: beyond bake_int16_max_radius (378 mm).
  const std::vector<PosedBone> bones = {tetrahedron("pelvis", "RTH", Eigen::Vector3d(0, -900, 0), 500.0)};
  EXPECT_NEAR(bake_int16_max_radius, 378.4, 0.1);
  try {
    bake_vertices(example_trial(), bones, folder / "out.bake", BakeFormat::binary_int16);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bone pelvis reaches 433.0127"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("use float32"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

TEST(DefaultBakeFormat, is_the_vtk_series_for_a_collection_or_a_folder_and_float32_otherwise) {
  EXPECT_EQ(default_bake_format("out/walk.pvd"), BakeFormat::vtk_series);
  EXPECT_EQ(default_bake_format("out/walk"), BakeFormat::vtk_series);
  EXPECT_EQ(default_bake_format("out/walk/"), BakeFormat::vtk_series);
  EXPECT_EQ(default_bake_format("out/walk.bin"), BakeFormat::binary_float32);
}

TEST(ParseBakeFormat, knows_the_four_names_and_lists_them_otherwise) {
  EXPECT_EQ(parse_bake_format("float32"), BakeFormat::binary_float32);
  EXPECT_EQ(parse_bake_format("float64"), BakeFormat::binary_float64);
  EXPECT_EQ(parse_bake_format("int16"), BakeFormat::binary_int16);
  EXPECT_EQ(parse_bake_format("vtk"), BakeFormat::vtk_series);
  try {
    parse_bake_format("hdf5");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "bake format \"hdf5\": expected float32, float64, int16 or vtk");
  }
}

}  // namespace
}  // namespace vakhum
