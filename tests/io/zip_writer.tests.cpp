#include "vakhum/io/zip_writer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../imaging/python_check.h"
#include "../test_support/libzip_writer.h"
#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

// Bytes that deflate well (text) and bytes that do not (seeded noise).
std::string text_bytes() {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "line " + std::to_string(i) + " of the member\n";
  return text;
}
std::string noise_bytes(std::size_t size) {
  std::mt19937 random(7);
  std::string bytes(size, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  return bytes;
}

std::vector<ZipOutputMember> sample_members() {
  return {{"sequence1/", "", ZipMethod::store},
          {"sequence1/IM0001", text_bytes(), ZipMethod::deflate},
          {"sequence1/noise.bin", noise_bytes(70000), ZipMethod::deflate},
          {"readme.txt", "stored, not deflated\n", ZipMethod::store},
          {"empty", "", ZipMethod::deflate}};
}

TEST(ZipWriter, our_reader_lists_the_members_in_order_with_methods_sizes_and_crcs_and_reads_them) {
  ScratchDirectory scratch;
  const fs::path archive = scratch / "subject_dataset1_sequence1.zip";
  const auto members = sample_members();
  write_zip_archive(archive, members);
  const auto listed = list_zip_members(archive);
  ASSERT_EQ(listed.size(), members.size());
  for (std::size_t i = 0; i < members.size(); ++i) {
    SCOPED_TRACE(members[i].name);
    EXPECT_EQ(listed[i].name, members[i].name);
    EXPECT_EQ(listed[i].size, members[i].bytes.size());
    EXPECT_EQ(listed[i].crc, test::zlib_crc32(members[i].bytes));
    const bool stored = members[i].method == ZipMethod::store || members[i].name.back() == '/';
    EXPECT_EQ(listed[i].method, stored ? 0 : 8);
    if (!listed[i].is_folder()) {
      EXPECT_EQ(read_zip_member(archive, members[i].name), members[i].bytes);
    }
  }
  EXPECT_LT(listed[1].compressed_size, listed[1].size / 4);  // text deflates
  EXPECT_TRUE(listed[0].is_folder());
  // And through input_file.h, as every command reads its inputs.
  EXPECT_EQ(read_file(archive / "sequence1" / "IM0001"), text_bytes());
  EXPECT_TRUE(is_input_folder(archive / "sequence1"));
  const InputListing listing = list_input_files(archive);
  EXPECT_TRUE(listing.problems.empty());
  EXPECT_EQ(listing.files.size(), 4u);  // the folder entry is not a file
}

TEST(ZipWriter, the_same_members_give_the_same_bytes_whatever_the_time_zone_and_the_level_changes_them) {
  const auto members = sample_members();
  const std::string first = zip_archive_bytes(members);
  const char* old_zone = std::getenv("TZ");
  const std::string saved = old_zone ? old_zone : "";
  setenv("TZ", "Pacific/Kiritimati", 1);  // UTC+14
  tzset();
  const std::string second = zip_archive_bytes(members);
  if (old_zone) setenv("TZ", saved.c_str(), 1); else unsetenv("TZ");
  tzset();
  EXPECT_TRUE(first == second);  // (not EXPECT_EQ: it would print both archives)
  EXPECT_FALSE(zip_archive_bytes(members, {.deflate_level = 1}) == first);
  EXPECT_FALSE(zip_archive_bytes(members, {.time = {.year = 2003, .month = 5, .day = 14}}) == first);
}

TEST(ZipWriter, pythons_zipfile_reads_the_names_order_times_methods_attributes_and_bytes) {
  if (!test::python_has("zipfile")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 is missing");
  ScratchDirectory scratch;
  auto members = sample_members();
  write_zip_archive(scratch / "a.zip", members, {.deflate_level = 9, .time = {2003, 5, 14, 16, 42, 58}});
  write_zip_archive(scratch / "empty.zip", {});
  // Python prints each member's facts; what it prints is compared with the
  // members given (the test's own data), not with anything our reader says.
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
import zipfile, zlib, hashlib, sys
folder = sys.argv[0].rsplit('/', 1)[0]
with zipfile.ZipFile(folder + '/a.zip') as z:
    assert z.testzip() is None, 'bad CRC'
    for i in z.infolist():
        data = z.read(i)
        print(i.filename, i.date_time, i.compress_type, oct(i.external_attr >> 16), i.create_system,
              len(i.extra), len(data), hashlib.sha256(data).hexdigest(), i.flag_bits & 0x8)
with zipfile.ZipFile(folder + '/empty.zip') as z:
    print('empty', len(z.infolist()))
)",
                                           ok);
  ASSERT_TRUE(ok) << out;
  std::string expected;
  for (const auto& m : members) {
    const bool folder = m.name.back() == '/';
    const bool stored = folder || m.method == ZipMethod::store;
    expected += m.name + " (2003, 5, 14, 16, 42, 58) " + (stored ? "0" : "8") + " " +
                (folder ? "0o40755" : "0o100644") + " 3 0 " + std::to_string(m.bytes.size()) + " " +
                sha256_hex(m.bytes) + " 0\n";
  }
  expected += "empty 0\n";
  EXPECT_EQ(out, expected);
}

TEST(ZipWriter, unsafe_or_repeated_names_and_bad_options_are_refused_and_nothing_is_written) {
  ScratchDirectory scratch;
  const fs::path archive = scratch / "out.zip";
  const auto refused = [&](std::vector<ZipOutputMember> members, ZipWriteOptions options, const std::string& words) {
    SCOPED_TRACE(words);
    try {
      write_zip_archive(archive, members, options);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(archive));
  };
  for (const char* name : {"../x", "a/../../x", "/etc/passwd", "C:\\x", "a\\b", "a//b", "./a", "", "a\nb"}) {
    refused({{"ok", "1"}, {name, "2"}}, {}, "unsafe member name");
  }
  refused({{"a", "1"}, {"a", "2"}}, {}, "'a' is given twice");
  refused({{"dir/", "bytes"}}, {}, "is a folder");
  refused({{"a", "1"}}, {.deflate_level = 0}, "deflate level 0");
  refused({{"a", "1"}}, {.time = {1979, 12, 31, 0, 0, 0}}, "cannot be a DOS time");
  refused({{"a", "1"}}, {.time = {2000, 1, 1, 0, 0, 1}}, "cannot be a DOS time");
  // An archive already there is left as it was.
  write_zip_archive(archive, {{"kept", "1"}});
  EXPECT_THROW(write_zip_archive(archive, {{"../x", "2"}}), InputError);
  EXPECT_EQ(read_zip_member(archive, "kept"), "1");
}

}  // namespace
}  // namespace vakhum
