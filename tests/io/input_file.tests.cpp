#include "vakhum/io/input_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../imaging/synthetic_ct.h"
#include "../test_support/expect_error.h"
#include "../test_support/libzip_writer.h"
#include "../test_support/scratch.h"
#include "../surface/test_meshes.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/gzip.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/obj.h"
#include "vakhum/surface/ply.h"
#include "vakhum/surface/stl.h"
#include "vakhum/surface/surf.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

using Members = std::vector<std::pair<std::string, std::string>>;  // name, bytes

/// Writes the members, in this order, into the zip archive `file`
/// (test_support/libzip_writer.h); every other file member is stored, the
/// rest deflated. A name ending in '/' with no bytes is a folder entry.
void write_mixed_zip(const fs::path& file, const Members& members) {
  std::vector<test::ZipEntry> entries;
  bool store = false;
  for (const auto& [name, bytes] : members) {
    const bool folder = name.ends_with('/') && bytes.empty();
    entries.push_back(folder ? test::folder(name) : store ? test::stored(name, bytes) : test::deflated(name, bytes));
    if (!folder) store = !store;
  }
  test::write_zip(file, entries);
}

/// Every regular file under `folder`, as members named by their relative paths.
Members members_of_folder(const fs::path& folder) {
  Members members;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) {
      members.emplace_back(entry.path().lexically_relative(folder).generic_string(), test::file_bytes(entry.path()));
    }
  }
  std::sort(members.begin(), members.end());
  return members;
}

/// Every path under `folder` with its bytes ("" for a folder): what a test
/// compares to show that nothing was written.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    files[entry.path().string()] = entry.is_regular_file() ? test::file_bytes(entry.path()) : "";
  }
  return files;
}

std::vector<std::string> strings(const std::vector<fs::path>& paths) {
  std::vector<std::string> out;
  for (const fs::path& path : paths) out.push_back(path.string());
  return out;
}

// A.zip: a file at the root, a folder with an entry, a folder without one
// (only its members' names say it is there), an inner archive.
struct Archive {
  ScratchDirectory scratch;
  fs::path zip = scratch / "A.zip";
  std::string femur = "solid femur\nendsolid femur\n";
  Archive() {
    scratch.write("loose.txt", "loose");
    write_mixed_zip(zip, {{"femur.stl", femur},
                    {"dir/", ""},
                    {"dir/a.txt", "aaa"},
                    {"implicit/deeper/b.txt", "bbbb"},
                    {"inner.zip", "PK not opened"}});
  }
  std::string at(const std::string& member) const { return zip.string() + "/" + member; }
};

TEST(InputFile, archive_location_is_none_for_a_path_that_exists_or_crosses_no_archive) {
  const Archive a;
  EXPECT_FALSE(archive_location(a.scratch / "loose.txt").has_value());
  EXPECT_FALSE(archive_location(a.scratch / "none.txt").has_value());
  EXPECT_FALSE(archive_location(a.zip).has_value());  // the archive itself is a plain file
  EXPECT_FALSE(archive_location(a.scratch / "none.zip" / "femur.stl").has_value());
  EXPECT_FALSE(archive_location(a.scratch / "loose.txt" / "x").has_value());
  // A folder named like an archive is a folder.
  fs::create_directories(a.scratch / "folder.zip");
  a.scratch.write("folder.zip/x.stl", "x");
  EXPECT_FALSE(archive_location(a.scratch / "folder.zip" / "x.stl").has_value());
  EXPECT_FALSE(archive_location(a.scratch / "folder.zip" / "y.stl").has_value());
}

TEST(InputFile, archive_location_splits_at_the_first_archive_and_keeps_a_folder_slash) {
  const Archive a;
  const auto member = archive_location(a.at("dir/a.txt"));
  ASSERT_TRUE(member.has_value());
  EXPECT_EQ(member->archive, a.zip);
  EXPECT_EQ(member->member, "dir/a.txt");
  const auto missing = archive_location(a.at("x/y/z.stl"));  // split without a look inside
  ASSERT_TRUE(missing.has_value());
  EXPECT_EQ(missing->member, "x/y/z.stl");
  const auto root = archive_location(a.zip.string() + "/");
  ASSERT_TRUE(root.has_value());
  EXPECT_EQ(root->archive, a.zip);
  EXPECT_EQ(root->member, "");
  const auto folder = archive_location(a.at("dir/"));
  ASSERT_TRUE(folder.has_value());
  EXPECT_EQ(folder->member, "dir/");
  EXPECT_EQ(archive_location(a.at("dir"))->member, "dir");
  // An archive inside the archive is an ordinary member.
  const auto inner = archive_location(a.at("inner.zip/x.stl"));
  ASSERT_TRUE(inner.has_value());
  EXPECT_EQ(inner->archive, a.zip);
  EXPECT_EQ(inner->member, "inner.zip/x.stl");
  // Any case of the extension.
  fs::copy_file(a.zip, a.scratch / "B.ZIP");
  EXPECT_EQ(archive_location(a.scratch / "B.ZIP" / "femur.stl")->archive, a.scratch / "B.ZIP");
}

TEST(InputFile, archive_location_refuses_dot_components_inside_an_archive) {
  const Archive a;
  for (const std::string member : {"../../x", "../x", "./femur.stl", "dir/../femur.stl", "dir/./a.txt", ".."}) {
    const std::string path = a.at(member);
    EXPECT_EQ(test::parse_error_message([&] { archive_location(path); }),
              a.zip.string() + ": member path '" + path + "': '.' and '..' are not allowed inside an archive")
        << member;
  }
}

TEST(InputFile, members_are_input_files_and_folders_inside_an_archive_are_input_folders) {
  const Archive a;
  EXPECT_TRUE(is_input_file(a.scratch / "loose.txt"));
  EXPECT_TRUE(is_input_file(a.at("femur.stl")));
  EXPECT_TRUE(is_input_file(a.at("dir/a.txt")));
  EXPECT_TRUE(is_input_file(a.at("implicit/deeper/b.txt")));
  EXPECT_TRUE(is_input_file(a.at("inner.zip")));
  EXPECT_FALSE(is_input_file(a.at("missing.stl")));
  EXPECT_FALSE(is_input_file(a.at("dir")));
  EXPECT_FALSE(is_input_file(a.at("dir/")));
  EXPECT_FALSE(is_input_file(a.zip.string() + "/"));
  EXPECT_FALSE(is_input_file(a.at("inner.zip/x")));
  EXPECT_FALSE(is_input_file(a.at("../loose.txt")));
  EXPECT_FALSE(is_input_file(a.scratch / "none.txt"));
  EXPECT_FALSE(is_input_file(a.scratch / "none.zip" / "femur.stl"));

  EXPECT_TRUE(is_input_folder(a.scratch / ""));
  EXPECT_TRUE(is_input_folder(a.zip));
  EXPECT_TRUE(is_input_folder(a.zip.string() + "/"));
  EXPECT_TRUE(is_input_folder(a.at("dir")));
  EXPECT_TRUE(is_input_folder(a.at("dir/")));
  EXPECT_TRUE(is_input_folder(a.at("implicit")));
  EXPECT_TRUE(is_input_folder(a.at("implicit/deeper/")));
  EXPECT_FALSE(is_input_folder(a.at("femur.stl")));
  EXPECT_FALSE(is_input_folder(a.at("femur")));
  EXPECT_FALSE(is_input_folder(a.at("impl")));  // a prefix of a folder's name is no folder
  EXPECT_FALSE(is_input_folder(a.at("missing/")));
  EXPECT_FALSE(is_input_folder(a.at("../")));
  EXPECT_FALSE(is_input_folder(a.scratch / "loose.txt"));
  EXPECT_FALSE(is_input_folder(a.scratch / "none"));

  // A damaged archive holds no input file.
  a.scratch.write("bad.zip", "not a zip");
  EXPECT_FALSE(is_input_file(a.scratch / "bad.zip" / "femur.stl"));
  EXPECT_FALSE(is_input_folder(a.scratch / "bad.zip" / "dir"));
}

TEST(InputFile, a_member_reads_as_the_file_it_was) {
  const Archive a;
  EXPECT_EQ(read_file(a.at("femur.stl")), a.femur);
  EXPECT_EQ(read_file(a.at("implicit/deeper/b.txt")), "bbbb");
  EXPECT_EQ(read_file(a.scratch / "loose.txt"), "loose");
  EXPECT_EQ(read_file_head(a.at("femur.stl"), 5), "solid");
  EXPECT_EQ(read_file_head(a.at("femur.stl"), 1000), a.femur);
  EXPECT_EQ(read_file_head(a.scratch / "loose.txt", 3), "loo");
  EXPECT_EQ(input_file_size(a.at("femur.stl")), a.femur.size());
  EXPECT_EQ(input_file_size(a.scratch / "loose.txt"), 5u);
  EXPECT_EQ(input_file_size(a.at("dir/")), 0u);  // a folder entry, as declared

  const InputFile file(a.at("femur.stl"));
  ASSERT_NE(file.get(), nullptr);
  char buffer[64] = {};
  const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
  EXPECT_EQ(std::string(buffer, got), a.femur);
  ASSERT_EQ(std::fseek(file.get(), 6, SEEK_SET), 0);
  EXPECT_EQ(std::fgetc(file.get()), 'f');
  ASSERT_EQ(std::fseek(file.get(), 0, SEEK_END), 0);
  EXPECT_EQ(std::ftell(file.get()), static_cast<long>(a.femur.size()));

  const auto stream = open_input_stream(a.at("dir/a.txt"));
  std::string text;
  *stream >> text;
  EXPECT_EQ(text, "aaa");
  stream->clear();
  stream->seekg(1);
  EXPECT_EQ(stream->get(), 'a');
  EXPECT_EQ(test::file_bytes(a.scratch / "loose.txt"), "loose");
}

TEST(InputFile, an_empty_member_reads_as_an_empty_file) {
  const ScratchDirectory dir;
  write_mixed_zip(dir / "e.zip", {{"x", "1"}, {"empty.txt", ""}});
  EXPECT_EQ(read_file(dir / "e.zip" / "empty.txt"), "");
  EXPECT_EQ(read_file_head(dir / "e.zip" / "empty.txt", 84), "");
  EXPECT_EQ(input_file_size(dir / "e.zip" / "empty.txt"), 0u);
  const InputFile file(dir / "e.zip" / "empty.txt");
  ASSERT_NE(file.get(), nullptr);
  EXPECT_EQ(std::fgetc(file.get()), EOF);
  EXPECT_EQ(open_input_stream(dir / "e.zip" / "empty.txt")->get(), EOF);
}

TEST(InputFile, a_missing_member_is_a_parse_error_naming_the_archive_and_the_member) {
  const Archive a;
  const std::string expected = a.zip.string() + ": member 'dir/b.txt': no such member in the archive";
  EXPECT_EQ(test::parse_error_message([&] { read_file(a.at("dir/b.txt")); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { InputFile file(a.at("dir/b.txt")); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { open_input_stream(a.at("dir/b.txt")); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { read_file(a.at("dir/")); }), a.zip.string() + ": member 'dir/': is a folder, not a file");
  // The archive's root folder is no file either.
  const std::string root = test::parse_error_message([&] { read_file(a.zip.string() + "/"); });
  EXPECT_EQ(root.rfind(a.zip.string() + ": member '': ", 0), 0u) << root;
  EXPECT_EQ(read_file_head(a.at("dir/b.txt"), 84), "");
  EXPECT_FALSE(input_file_size(a.at("dir/b.txt")).has_value());
  // A plain file that is missing is no parse error: the message still names it.
  try {
    read_file(a.scratch / "none.txt");
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    ADD_FAILURE() << "a ParseError: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind((a.scratch / "none.txt").string() + ": cannot open file", 0), 0u) << e.what();
  }
  EXPECT_EQ(read_file_head(a.scratch / "none.txt", 84), "");
  EXPECT_FALSE(input_file_size(a.scratch / "none.txt").has_value());
  EXPECT_THROW(InputFile(a.scratch / "none.txt"), std::runtime_error);
  EXPECT_THROW(open_input_stream(a.scratch / "none.txt"), std::runtime_error);
}

TEST(InputFile, a_damaged_archive_is_a_parse_error_naming_it) {
  const ScratchDirectory dir;
  dir.write("bad.zip", "PK\x03\x04 but cut here");
  const std::string expected =
      (dir / "bad.zip").string() +
      ": member 'femur.stl': not a zip archive, or truncated (no end of central directory record)";
  EXPECT_EQ(test::parse_error_message([&] { read_file(dir / "bad.zip" / "femur.stl"); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { InputFile file(dir / "bad.zip" / "femur.stl"); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { read_mesh(dir / "bad.zip" / "femur.stl"); }), expected);
  EXPECT_EQ(read_file_head(dir / "bad.zip" / "femur.stl", 84), "");
}

TEST(InputFile, dot_dot_through_an_archive_never_reaches_the_file_system_outside_it) {
  const ScratchDirectory dir;
  // top/x lies where top/sub/A.zip/../../x points if read as a plain path.
  fs::create_directories(dir / "top/sub");
  dir.write("top/x", "outside");
  dir.write("top/sub/x", "outside too");
  write_mixed_zip(dir / "top/sub/A.zip", {{"../../x", "escaped"}, {"../x", "escaped"}, {"x", "inside"}});
  const auto before = snapshot(dir / "");
  const fs::path archive = dir / "top/sub/A.zip";
  for (const std::string tail : {"/../../x", "/../x", "/./x", "/sub/../x"}) {
    const std::string path = archive.string() + tail;
    SCOPED_TRACE(path);
    const std::string expected =
        archive.string() + ": member path '" + path + "': '.' and '..' are not allowed inside an archive";
    EXPECT_EQ(test::parse_error_message([&] { read_file(path); }), expected);
    EXPECT_EQ(test::parse_error_message([&] { InputFile file(path); }), expected);
    EXPECT_EQ(test::parse_error_message([&] { open_input_stream(path); }), expected);
    EXPECT_EQ(test::parse_error_message([&] { archive_location(path); }), expected);
    EXPECT_FALSE(is_input_file(path));
    EXPECT_FALSE(is_input_folder(path));
    EXPECT_EQ(read_file_head(path, 84), "");
    EXPECT_FALSE(input_file_size(path).has_value());
  }
  // The readers go through the same layer.
  const std::string mesh = archive.string() + "/../../x.stl";
  EXPECT_EQ(test::parse_error_message([&] { read_mesh(mesh); }),
            archive.string() + ": member path '" + mesh + "': '.' and '..' are not allowed inside an archive");
  EXPECT_EQ(read_file(archive / "x"), "inside");
  // Nothing was written, inside the scratch folder or out of it.
  EXPECT_EQ(snapshot(dir / ""), before);
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST(InputFile, a_folder_lists_its_loose_files_and_the_members_of_its_archives_sorted) {
  const ScratchDirectory dir;
  fs::create_directories(dir / "data/sub");
  dir.write("data/b.txt", "b");
  dir.write("data/sub/c.txt", "c");
  write_mixed_zip(dir / "data/a.zip", {{"z.stl", "z"}, {"dir/", ""}, {"dir/m.stl", "m"}, {"inner.zip", "inner"}});
  write_mixed_zip(dir / "data/sub/d.ZIP", {{"1", "one"}});
  dir.write("data/bad.zip", "not a zip");
  write_mixed_zip(dir / "data/evil.zip", {{"../../x", "x"}, {"/etc/x", "x"}, {"a/../b", "x"}, {"C:\\x", "x"},
                                    {"a\\b", "x"}, {"a//b", "x"}, {"ok/b.stl", "ok"}});
  const fs::path data = dir / "data";
  const InputListing listing = list_input_files(data);
  EXPECT_EQ(strings(listing.files),
            (std::vector<std::string>{(data / "a.zip/dir/m.stl").string(), (data / "a.zip/inner.zip").string(),
                                      (data / "a.zip/z.stl").string(), (data / "b.txt").string(),
                                      (data / "evil.zip/ok/b.stl").string(), (data / "sub/c.txt").string(),
                                      (data / "sub/d.ZIP/1").string()}));
  const std::string evil = (data / "evil.zip").string();
  std::vector<std::string> expected = {
      (data / "bad.zip").string() + ": not a zip archive, or truncated (no end of central directory record); left out"};
  for (const char* name : {"../../x", "/etc/x", "a/../b", "C:\\x", "a\\b", "a//b"}) {
    expected.push_back(evil + ": member '" + name + "': unsafe name (absolute, or with '..'); left out");
  }
  std::vector<std::string> problems = listing.problems;
  std::sort(problems.begin(), problems.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(problems, expected);
  for (const fs::path& file : listing.files) {
    EXPECT_TRUE(is_input_file(file)) << file;
    EXPECT_NO_THROW(read_file(file)) << file;
  }
}

TEST(InputFile, an_archive_and_a_folder_inside_it_list_their_members) {
  const Archive a;
  EXPECT_EQ(strings(list_input_files(a.zip).files),
            (std::vector<std::string>{a.at("dir/a.txt"), a.at("femur.stl"), a.at("implicit/deeper/b.txt"),
                                      a.at("inner.zip")}));
  EXPECT_EQ(strings(list_input_files(a.zip.string() + "/").files), strings(list_input_files(a.zip).files));
  EXPECT_EQ(strings(list_input_files(a.at("dir")).files), (std::vector<std::string>{a.at("dir/a.txt")}));
  EXPECT_EQ(strings(list_input_files(a.at("dir/")).files), (std::vector<std::string>{a.at("dir/a.txt")}));
  EXPECT_EQ(strings(list_input_files(a.at("implicit")).files),
            (std::vector<std::string>{a.at("implicit/deeper/b.txt")}));
  // One file, in an archive or not, lists itself.
  EXPECT_EQ(strings(list_input_files(a.at("femur.stl")).files), (std::vector<std::string>{a.at("femur.stl")}));
  EXPECT_EQ(strings(list_input_files(a.scratch / "loose.txt").files),
            (std::vector<std::string>{(a.scratch / "loose.txt").string()}));
  EXPECT_TRUE(list_input_files(a.zip).problems.empty());
  EXPECT_THROW(list_input_files(a.at("missing/")), InputError);
  EXPECT_THROW(list_input_files(a.scratch / "none"), InputError);
  // An archive that cannot be opened is a problem, not an error.
  a.scratch.write("bad.zip", "not a zip");
  const InputListing bad = list_input_files(a.scratch / "bad.zip");
  EXPECT_TRUE(bad.files.empty());
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_EQ(bad.problems[0].rfind((a.scratch / "bad.zip").string() + ": not a zip archive", 0), 0u) << bad.problems[0];
}

// The same mesh in each format, loose and as members of one archive.
TEST(InputFile, every_mesh_format_reads_the_same_from_an_archive_as_loose) {
  const ScratchDirectory dir;
  const fs::path loose = dir / "loose";
  fs::create_directories(loose);
  const TriMesh mesh = test::icosphere(2, 25.0, Eigen::Vector3d(1, -2, 300));
  write_stl(mesh, loose / "binary.stl");
  write_stl(mesh, loose / "ascii.stl", StlEncoding::ascii);
  write_surf(mesh, loose / "binary.surf");
  write_surf(mesh, loose / "ascii.surf", SurfEncoding::ascii);
  write_obj(mesh, loose / "mesh.obj");
  write_ply(mesh, loose / "binary.ply");
  write_ply(mesh, loose / "ascii.ply", PlyEncoding::ascii);
  write_vrml(mesh, loose / "mesh.wrl");
  write_file_atomically(loose / "mesh.wrl.gz", gzip_compress(test::file_bytes(loose / "mesh.wrl")));
  // A VRML scene that inlines a part beside it: found beside it in the archive too.
  fs::create_directories(loose / "scene");
  fs::copy_file(loose / "mesh.wrl", loose / "scene/part.wrl");
  write_file_atomically(loose / "scene/scene.wrl",
                        "#VRML V2.0 utf8\nTransform { translation 0 0 10 children [ Inline { url \"part.wrl\" } ] }\n");
  write_mixed_zip(dir / "meshes.zip", members_of_folder(loose));

  const std::vector<std::string> names = {"binary.stl", "ascii.stl", "binary.surf", "ascii.surf", "mesh.obj",
                                          "binary.ply", "ascii.ply", "mesh.wrl",    "mesh.wrl.gz", "scene/scene.wrl"};
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const fs::path member = dir / "meshes.zip" / name;
    ASSERT_TRUE(is_input_file(member));
    EXPECT_EQ(detect_mesh_format(member), detect_mesh_format(loose / name));
    const TriMesh expected = read_mesh(loose / name);
    const TriMesh got = read_mesh(member);
    EXPECT_EQ(got.vertices, expected.vertices);
    EXPECT_EQ(got.triangles, expected.triangles);
    EXPECT_EQ(got.triangle_patch, expected.triangle_patch);
    ASSERT_EQ(got.patches.size(), expected.patches.size());
    for (std::size_t i = 0; i < got.patches.size(); ++i) EXPECT_EQ(got.patches[i].name, expected.patches[i].name);
    EXPECT_EQ(got.amira_parameters, expected.amira_parameters);
    EXPECT_EQ(got.triangles.size(), mesh.triangles.size());
  }
  EXPECT_DOUBLE_EQ(read_mesh(dir / "meshes.zip" / "scene/scene.wrl").vertices.front().z(),
            read_mesh(loose / "mesh.wrl").vertices.front().z() + 10);
}

TEST(InputFile, a_damaged_mesh_member_is_reported_with_the_archive_and_the_member) {
  const ScratchDirectory dir;
  write_mixed_zip(dir / "m.zip", {{"empty.stl", ""}, {"broken.stl", "solid broken\n facet normal 0 0 1\n  outer loop\n"}});
  const std::string message = test::parse_error_message([&] { read_mesh(dir / "m.zip" / "broken.stl"); });
  EXPECT_EQ(message.rfind((dir / "m.zip" / "broken.stl").string() + ":", 0), 0u) << message;
  EXPECT_EQ(test::parse_error_message([&] { read_mesh(dir / "m.zip" / "empty.stl"); }),
            (dir / "m.zip" / "empty.stl").string() + ": empty file: expected a binary or ASCII STL");
}

TEST(InputFile, text_tables_and_trials_read_the_same_from_an_archive_as_loose) {
  const ScratchDirectory dir;
  const std::string table =
      "N\tName\tB\tS\tX\tY\tZ\n"
      "1\tIS2\t1\t1\t-88.5\t-67.6\t257.4\n"
      "9\tMSA\t1\t0\t-78.2\t-73.2\t220.65\n"
      "23\tRAC\t2\t2\t-168.261\t56.86219\t150.5486\n";
  const std::string alignment =
      "# C_low->up of subject006\nfrom low to up\n1 0 0 10\n0 1 0 -20\n0 0 1 500.5\n0 0 0 1\n";
  const std::string registration =
      "subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\n"
      "subject006\tpelvis\t69.2822\t-69.2822\t69.2822\t184.717\t-1483\t-220.116\n"
      "Subject006\tRightShank\t-137.9453\t139.2437\t-135.8641\t195.047\t-1994.72\t-257.861\n";
  const std::string pgd(example_trial_text());
  const fs::path loose = dir / "loose";
  fs::create_directories(loose);
  write_file_atomically(loose / "table6.tsv", table);
  write_file_atomically(loose / "C.txt", alignment);
  write_file_atomically(loose / "table3.txt", registration);
  write_file_atomically(loose / std::string(example_trial_name), pgd);
  write_mixed_zip(dir / "subj006.zip", {{"landmarks/table6.tsv", table},
                                  {"C.txt", alignment},
                                  {"table3.txt", registration},
                                  {"pgd/" + std::string(example_trial_name), pgd}});
  const fs::path zip = dir / "subj006.zip";

  EXPECT_EQ(format_landmark_table(read_landmark_table(zip / "landmarks/table6.tsv")),
            format_landmark_table(read_landmark_table(loose / "table6.tsv")));
  EXPECT_EQ(read_landmark_table(zip / "landmarks/table6.tsv").rows.size(), 3u);
  EXPECT_EQ(read_alignment(zip / "C.txt").matrix, read_alignment(loose / "C.txt").matrix);
  EXPECT_EQ(read_alignment(zip / "C.txt").matrix(2, 3), 500.5);
  EXPECT_EQ(format_registration_table_tsv(read_registration_table(zip / "table3.txt")),
            format_registration_table_tsv(read_registration_table(loose / "table3.txt")));
  const Trial from_zip = read_pgd(zip / "pgd" / std::string(example_trial_name));
  EXPECT_EQ(format_pgd(from_zip), format_pgd(read_pgd(loose / std::string(example_trial_name))));
  EXPECT_EQ(trial_segments(from_zip).size(), 7u);
}

TEST(InputFile, a_malformed_table_in_an_archive_names_the_member_and_the_line) {
  const ScratchDirectory dir;
  write_mixed_zip(dir / "t.zip", {{"table6.tsv", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t0\t132.053\n2\tLAS\t1\tx\t0\t0\n"},
                            {"C.txt", "from low to up\n1 0 0\n"}});
  const std::string table = test::parse_error_message([&] { read_landmark_table(dir / "t.zip" / "table6.tsv"); });
  EXPECT_EQ(table.rfind((dir / "t.zip" / "table6.tsv").string() + ":3: ", 0), 0u) << table;
  const std::string alignment = test::parse_error_message([&] { read_alignment(dir / "t.zip" / "C.txt"); });
  EXPECT_EQ(alignment.rfind((dir / "t.zip" / "C.txt").string() + ":", 0), 0u) << alignment;
}

// Two synthetic sequences (tests/imaging/synthetic_ct.h), loose and zipped.
struct ZippedCt {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  fs::path loose = scratch / "ct";
  fs::path zip = scratch / "ct.zip";
  ZippedCt() {
    study.size = 24;
    test::write_two_sequences(loose, study);
    write_mixed_zip(zip, members_of_folder(loose));
  }
};

TEST(InputFile, dicom_files_in_an_archive_scan_and_stack_as_the_loose_files_do) {
  const ZippedCt ct;
  const DicomScan loose = scan_dicom(ct.loose, 2);
  const DicomScan zipped = scan_dicom(ct.zip, 2);
  EXPECT_EQ(zipped.files, 41u + 29u);
  EXPECT_EQ(zipped.files, loose.files);
  EXPECT_TRUE(zipped.problems.empty()) << zipped.problems.front();
  ASSERT_EQ(zipped.slices.size(), loose.slices.size());
  for (std::size_t i = 0; i < zipped.slices.size(); ++i) {
    const DicomSlice& z = zipped.slices[i];
    const DicomSlice& l = loose.slices[i];
    EXPECT_EQ(z.file, ct.zip / l.file.lexically_relative(ct.loose));
    EXPECT_EQ(z.sop_instance_uid, l.sop_instance_uid);
    EXPECT_EQ(z.series_uid, l.series_uid);
    EXPECT_EQ(z.position, l.position);
    EXPECT_EQ(z.rows, l.rows);
    EXPECT_EQ(z.pixel_offset, l.pixel_offset);
    EXPECT_EQ(z.pixel_bytes, l.pixel_bytes);
  }
  const DicomSlice header = read_dicom_header(zipped.slices[3].file);
  EXPECT_EQ(header.sop_instance_uid, zipped.slices[3].sop_instance_uid);
  EXPECT_EQ(header.instance_number, read_dicom_header(loose.slices[3].file).instance_number);

  const auto loose_datasets = group_ct_datasets(loose.slices);
  const auto zipped_datasets = group_ct_datasets(zipped.slices);
  ASSERT_EQ(zipped_datasets.size(), 1u);
  ASSERT_EQ(loose_datasets.size(), 1u);
  std::vector<std::string> problems;
  const Volume from_zip = load_volume(zipped_datasets[0], problems, 2);
  const Volume from_folder = load_volume(loose_datasets[0], problems, 2);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(from_zip.columns, from_folder.columns);
  EXPECT_EQ(from_zip.slices, from_folder.slices);
  EXPECT_TRUE(from_zip.voxels == from_folder.voxels);
}

TEST(InputFile, a_folder_inside_an_archive_scans_as_that_folder) {
  const ZippedCt ct;
  const DicomScan sequence = scan_dicom(ct.zip / "seq2", 1);
  EXPECT_EQ(sequence.files, 29u);
  EXPECT_EQ(sequence.slices.size(), 29u);
  const DicomScan loose = scan_dicom(ct.loose / "seq2", 1);
  ASSERT_EQ(loose.slices.size(), sequence.slices.size());
  for (std::size_t i = 0; i < loose.slices.size(); ++i) EXPECT_EQ(sequence.slices[i].position, loose.slices[i].position);
}

TEST(InputFile, a_damaged_dicom_member_is_left_out_with_the_archive_and_member_named) {
  const ZippedCt ct;
  Members members = members_of_folder(ct.loose);
  members[0].second.resize(members[0].second.size() / 2);  // pixel data cut short
  members.emplace_back("README.txt", "not DICOM");
  write_mixed_zip(ct.scratch / "cut.zip", members);
  const DicomScan scan = scan_dicom(ct.scratch / "cut.zip", 2);
  EXPECT_EQ(scan.files, 41u + 29u + 1u);
  EXPECT_EQ(scan.slices.size(), 41u + 29u - 1u);
  ASSERT_EQ(scan.problems.size(), 2u);
  const std::string cut = (ct.scratch / "cut.zip" / members[0].first).string() + ": ";
  EXPECT_TRUE(std::any_of(scan.problems.begin(), scan.problems.end(),
                          [&](const std::string& p) { return p.rfind(cut, 0) == 0; }))
      << scan.problems[0] << "\n" << scan.problems[1];
}

}  // namespace
}  // namespace vakhum
