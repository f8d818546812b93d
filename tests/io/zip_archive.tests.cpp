#include "vakhum/io/zip_archive.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../test_support/expect_error.h"
#include "../test_support/libzip_writer.h"
#include "../test_support/scratch.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

using test::deflated;
using test::folder;
using test::stored;
using test::write_zip;

std::uint32_t get_u16(const std::string& bytes, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at]) |
                                    static_cast<unsigned char>(bytes[at + 1]) << 8);
}
std::uint32_t get_u32(const std::string& bytes, std::size_t at) { return get_u16(bytes, at) | get_u16(bytes, at + 2) << 16; }
void put_u16(std::string& bytes, std::size_t at, std::uint32_t value) {
  bytes[at] = static_cast<char>(value & 0xff);
  bytes[at + 1] = static_cast<char>((value >> 8) & 0xff);
}
void put_u32(std::string& bytes, std::size_t at, std::uint32_t value) {
  put_u16(bytes, at, value & 0xffff);
  put_u16(bytes, at + 2, value >> 16);
}

// Where one member's records lie in an archive's bytes.
struct MemberRecords {
  std::size_t central;  ///< its central directory header
  std::size_t local;    ///< its local file header
  std::size_t data;     ///< its (compressed) data
};

// Offsets of the fields patched below, from the start of each header.
constexpr std::size_t central_flags = 8, central_method = 10, central_compressed = 20, central_size = 24;
constexpr std::size_t local_flags = 6, local_method = 8;

std::size_t end_of_central_directory(const std::string& zip) {
  const std::size_t at = zip.rfind(std::string("PK\x05\x06", 4));
  if (at == std::string::npos) throw std::runtime_error("no end of central directory record");
  return at;
}

MemberRecords records_of(const std::string& zip, const std::string& name) {
  const std::size_t end = end_of_central_directory(zip);
  const std::uint32_t count = get_u16(zip, end + 10);
  std::size_t at = get_u32(zip, end + 16);
  for (std::uint32_t i = 0; i < count; ++i) {
    if (get_u32(zip, at) != 0x02014b50) throw std::runtime_error("bad central directory header");
    const std::size_t name_length = get_u16(zip, at + 28);
    const std::size_t next = at + 46 + name_length + get_u16(zip, at + 30) + get_u16(zip, at + 32);
    if (zip.compare(at + 46, name_length, name) == 0 && name_length == name.size()) {
      const std::size_t local = get_u32(zip, at + 42);
      if (get_u32(zip, local) != 0x04034b50) throw std::runtime_error("bad local file header");
      return {at, local, local + 30 + get_u16(zip, local + 26) + get_u16(zip, local + 28)};
    }
    at = next;
  }
  throw std::runtime_error("no member " + name);
}

// Bytes that deflate to about a third: text-like, with some repetition.
std::string sample_bytes(std::size_t size) {
  std::string bytes;
  std::uint32_t state = 12345;
  while (bytes.size() < size) {
    state = state * 1103515245u + 12345u;
    bytes += "vertex " + std::to_string(state % 1000) + (state & 0x100 ? std::string(1, '\0') : "\n");
  }
  bytes.resize(size);
  return bytes;
}

// The message of the ParseError that `read` throws ("" if it throws none).
TEST(ZipArchive, stored_and_deflated_members_read_back_byte_for_byte_in_central_directory_order) {
  const ScratchDirectory dir;
  const std::string text = "solid cube\nendsolid cube\n";
  const std::string binary = sample_bytes(100000);
  write_zip(dir / "a.zip", {stored("notes.txt", text), folder("dir/"), deflated("dir/data.bin", binary),
                            stored("empty.txt", ""), deflated("b.txt", "b")});
  const std::vector<ZipMember> members = list_zip_members(dir / "a.zip");
  ASSERT_EQ(members.size(), 5u);
  const std::vector<std::string> names = {members[0].name, members[1].name, members[2].name, members[3].name,
                                          members[4].name};
  EXPECT_EQ(names, (std::vector<std::string>{"notes.txt", "dir/", "dir/data.bin", "empty.txt", "b.txt"}));
  EXPECT_EQ(members[0].method, ZIP_CM_STORE);
  EXPECT_EQ(members[0].size, text.size());
  EXPECT_EQ(members[0].compressed_size, text.size());
  EXPECT_EQ(members[0].crc, test::zlib_crc32(text));
  EXPECT_FALSE(members[0].is_folder());
  EXPECT_TRUE(members[1].is_folder());
  EXPECT_EQ(members[2].method, ZIP_CM_DEFLATE);
  EXPECT_EQ(members[2].size, binary.size());
  EXPECT_LT(members[2].compressed_size, binary.size());
  EXPECT_EQ(members[2].crc, test::zlib_crc32(binary));
  EXPECT_FALSE(members[2].encrypted);
  EXPECT_GT(members[2].mtime, 0);

  EXPECT_EQ(read_zip_member(dir / "a.zip", "notes.txt"), text);
  EXPECT_EQ(read_zip_member(dir / "a.zip", "dir/data.bin"), binary);
  EXPECT_EQ(read_zip_member(dir / "a.zip", "empty.txt"), "");
  EXPECT_EQ(read_zip_member(dir / "a.zip", "b.txt"), "b");
  // Again, from the archive this thread keeps open.
  EXPECT_EQ(read_zip_member(dir / "a.zip", "dir/data.bin"), binary);
}

TEST(ZipArchive, read_zip_member_head_gives_the_first_bytes_or_the_whole_shorter_member) {
  const ScratchDirectory dir;
  const std::string binary = sample_bytes(300000);
  write_zip(dir / "a.zip", {deflated("big.bin", binary), stored("short.txt", "abc")});
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "big.bin", 84), binary.substr(0, 84));
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "big.bin", 0), "");
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "big.bin", 1 << 20), binary);
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "short.txt", 84), "abc");
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member_head(dir / "a.zip", "missing.txt", 4); }),
            (dir / "a.zip").string() + ": member 'missing.txt': no such member in the archive");
}

TEST(ZipArchive, find_zip_member_matches_the_exact_name_folders_with_their_slash) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {folder("dir/"), stored("dir/femur_r.stl", "x")});
  const auto file = find_zip_member(dir / "a.zip", "dir/femur_r.stl");
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(file->name, "dir/femur_r.stl");
  EXPECT_EQ(file->size, 1u);
  const auto directory = find_zip_member(dir / "a.zip", "dir/");
  ASSERT_TRUE(directory.has_value());
  EXPECT_TRUE(directory->is_folder());
  EXPECT_FALSE(find_zip_member(dir / "a.zip", "dir").has_value());
  EXPECT_FALSE(find_zip_member(dir / "a.zip", "DIR/femur_r.stl").has_value());
  EXPECT_FALSE(find_zip_member(dir / "a.zip", "femur_r.stl").has_value());
  EXPECT_THROW(find_zip_member(dir / "none.zip", "x"), ParseError);
}

TEST(ZipArchive, a_missing_member_or_a_folder_is_a_parse_error_naming_the_archive_and_the_member) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {folder("dir/"), stored("dir/x.stl", "x")});
  const std::string archive = (dir / "a.zip").string();
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "dir/y.stl"); }),
            archive + ": member 'dir/y.stl': no such member in the archive");
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "dir/"); }),
            archive + ": member 'dir/': is a folder, not a file");
  try {
    read_zip_member(dir / "a.zip", "dir/y.stl");
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), archive);
    EXPECT_EQ(e.line(), 0u);
  }
}

TEST(ZipArchive, a_missing_archive_or_a_file_that_is_no_zip_archive_is_a_parse_error_naming_it) {
  const ScratchDirectory dir;
  EXPECT_EQ(test::parse_error_message([&] { list_zip_members(dir / "none.zip"); }),
            (dir / "none.zip").string() + ": cannot open the zip archive: no such file");
  fs::create_directories(dir / "folder.zip");
  EXPECT_EQ(test::parse_error_message([&] { list_zip_members(dir / "folder.zip"); }),
            (dir / "folder.zip").string() + ": cannot open the zip archive: no such file");
  dir.write("text.zip", "solid cube\nendsolid cube\n");
  EXPECT_EQ(test::parse_error_message([&] { list_zip_members(dir / "text.zip"); }),
            (dir / "text.zip").string() + ": not a zip archive, or truncated (no end of central directory record)");
  dir.write("zero.zip", "");
  EXPECT_THROW(list_zip_members(dir / "zero.zip"), ParseError);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "text.zip", "x.stl"); }),
            (dir / "text.zip").string() +
                ": member 'x.stl': not a zip archive, or truncated (no end of central directory record)");
}

TEST(ZipArchive, an_archive_with_no_member_lists_nothing) {
  const ScratchDirectory dir;
  dir.write("empty.zip", std::string("PK\x05\x06", 4) + std::string(18, '\0'));  // an end record only
  EXPECT_TRUE(list_zip_members(dir / "empty.zip").empty());
  EXPECT_FALSE(find_zip_member(dir / "empty.zip", "x").has_value());
}

TEST(ZipArchive, an_archive_cut_in_the_middle_or_without_its_central_directory_is_refused_as_truncated) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {deflated("a.txt", sample_bytes(5000)), stored("b.txt", "bbbb")});
  const std::string whole = test::file_bytes(dir / "a.zip");
  const std::string expected = ": not a zip archive, or truncated (no end of central directory record)";

  dir.write("half.zip", whole.substr(0, whole.size() / 2));
  EXPECT_EQ(test::parse_error_message([&] { list_zip_members(dir / "half.zip"); }), (dir / "half.zip").string() + expected);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "half.zip", "a.txt"); }),
            (dir / "half.zip").string() + ": member 'a.txt'" + expected);

  // The members' data, then nothing: the central directory and its end record are gone.
  const std::size_t central = get_u32(whole, end_of_central_directory(whole) + 16);
  dir.write("nodir.zip", whole.substr(0, central));
  EXPECT_EQ(test::parse_error_message([&] { list_zip_members(dir / "nodir.zip"); }), (dir / "nodir.zip").string() + expected);

  // The end record kept, the central directory it points to cut out.
  dir.write("hole.zip", whole.substr(0, central) + whole.substr(end_of_central_directory(whole)));
  const std::string hole = test::parse_error_message([&] { list_zip_members(dir / "hole.zip"); });
  EXPECT_EQ(hole, (dir / "hole.zip").string() + ": inconsistent zip archive (damaged central directory)");
}

TEST(ZipArchive, a_damaged_stored_member_is_refused_by_its_crc) {
  const ScratchDirectory dir;
  const std::string text = "solid cube\n  facet normal 0 0 1\nendsolid cube\n";
  write_zip(dir / "a.zip", {stored("good.txt", "fine"), stored("cube.stl", text)});
  std::string zip = test::file_bytes(dir / "a.zip");
  const MemberRecords records = records_of(zip, "cube.stl");
  ASSERT_EQ(zip.compare(records.data, text.size(), text), 0);
  zip[records.data + 7] = static_cast<char>(zip[records.data + 7] ^ 0x20);  // "cube" -> "cUbe"
  dir.write("a.zip", zip);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "cube.stl"); }),
            (dir / "a.zip").string() + ": member 'cube.stl': CRC error: the data are damaged");
  // Sniffing reads the head without the check; other members are unharmed.
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "cube.stl", 9), "solid cUb");
  EXPECT_EQ(read_zip_member(dir / "a.zip", "good.txt"), "fine");
}

TEST(ZipArchive, an_encrypted_member_is_refused) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {stored("secret.txt", "not really encrypted")});
  std::string zip = test::file_bytes(dir / "a.zip");
  const MemberRecords records = records_of(zip, "secret.txt");
  put_u16(zip, records.central + central_flags, get_u16(zip, records.central + central_flags) | 1);
  put_u16(zip, records.local + local_flags, get_u16(zip, records.local + local_flags) | 1);
  dir.write("a.zip", zip);
  const auto member = find_zip_member(dir / "a.zip", "secret.txt");
  ASSERT_TRUE(member.has_value());
  EXPECT_TRUE(member->encrypted);
  const std::string expected =
      (dir / "a.zip").string() + ": member 'secret.txt': encrypted member (vakhum reads unencrypted archives only)";
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "secret.txt"); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member_head(dir / "a.zip", "secret.txt", 4); }), expected);
}

TEST(ZipArchive, an_unsupported_compression_method_is_refused) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {deflated("femur_r.stl", sample_bytes(2000))});
  std::string zip = test::file_bytes(dir / "a.zip");
  const MemberRecords records = records_of(zip, "femur_r.stl");
  put_u16(zip, records.central + central_method, 97);
  put_u16(zip, records.local + local_method, 97);
  dir.write("a.zip", zip);
  const auto member = find_zip_member(dir / "a.zip", "femur_r.stl");
  ASSERT_TRUE(member.has_value());
  EXPECT_EQ(member->method, 97);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "femur_r.stl"); }),
            (dir / "a.zip").string() +
                ": member 'femur_r.stl': unsupported compression method (expected stored or deflate)");
}

TEST(ZipArchive, a_member_that_declares_more_than_1_gib_is_refused_before_any_memory_is_taken) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {deflated("huge.bin", sample_bytes(70000))});
  std::string zip = test::file_bytes(dir / "a.zip");
  const MemberRecords records = records_of(zip, "huge.bin");
  const std::uint32_t declared = 0x50000000;  // 1.25 GiB
  put_u32(zip, records.central + central_size, declared);
  dir.write("a.zip", zip);
  ASSERT_EQ(find_zip_member(dir / "a.zip", "huge.bin")->size, declared);
  const std::string expected = (dir / "a.zip").string() + ": member 'huge.bin': declares " + std::to_string(declared) +
                               " bytes, over the limit of 1073741824 (1 GiB)";
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "huge.bin"); }), expected);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member_head(dir / "a.zip", "huge.bin", 84); }), expected);
}

TEST(ZipArchive, a_member_above_64_kib_that_expands_more_than_1000_to_1_is_refused_as_a_zip_bomb) {
  const ScratchDirectory dir;
  const std::string zeros(std::size_t{2} << 20, '\0');
  write_zip(dir / "bomb.zip", {deflated("zeros.bin", zeros), deflated("small.bin", std::string(ratio_checked_from, '\0'))});
  const auto member = find_zip_member(dir / "bomb.zip", "zeros.bin");
  ASSERT_TRUE(member.has_value());
  ASSERT_GT(member->size / member->compressed_size, max_expansion_ratio);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "bomb.zip", "zeros.bin"); }),
            (dir / "bomb.zip").string() + ": member 'zeros.bin': declares an expansion of 2097152 bytes from " +
                std::to_string(member->compressed_size) + " (over 1000:1): refused as a zip bomb");
  // Up to 64 KiB the ratio is not held against a member (deflate cannot
  // reach 1000:1 on so little anyway).
  const auto small = find_zip_member(dir / "bomb.zip", "small.bin");
  ASSERT_GT(small->size / small->compressed_size, max_expansion_ratio / 2);
  EXPECT_EQ(read_zip_member(dir / "bomb.zip", "small.bin"), std::string(ratio_checked_from, '\0'));
}

TEST(ZipArchive, a_member_that_inflates_beyond_its_declared_size_is_refused) {
  const ScratchDirectory dir;
  const std::string bytes = sample_bytes(10000);
  write_zip(dir / "a.zip", {deflated("a.bin", bytes)});
  std::string zip = test::file_bytes(dir / "a.zip");
  put_u32(zip, records_of(zip, "a.bin").central + central_size, 5000);  // the central directory lies
  dir.write("a.zip", zip);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "a.bin"); }),
            (dir / "a.zip").string() + ": member 'a.bin': expands beyond its declared 5000 bytes");
  EXPECT_EQ(read_zip_member_head(dir / "a.zip", "a.bin", 20000), bytes.substr(0, 5000));
}

TEST(ZipArchive, a_member_that_inflates_to_less_than_its_declared_size_is_refused_as_truncated) {
  const ScratchDirectory dir;
  const std::string bytes = sample_bytes(10000);
  write_zip(dir / "a.zip", {deflated("a.bin", bytes)});
  std::string zip = test::file_bytes(dir / "a.zip");
  put_u32(zip, records_of(zip, "a.bin").central + central_size, 20000);
  dir.write("a.zip", zip);
  EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "a.zip", "a.bin"); }),
            (dir / "a.zip").string() + ": member 'a.bin': truncated data: 10000 of 20000 bytes");
}

TEST(ZipArchive, member_data_cut_short_is_refused_as_truncated) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {deflated("a.bin", sample_bytes(10000))});
  std::string zip = test::file_bytes(dir / "a.zip");
  const MemberRecords records = records_of(zip, "a.bin");
  // The central directory says the compressed data end half-way.
  put_u32(zip, records.central + central_compressed, get_u32(zip, records.central + central_compressed) / 2);
  dir.write("a.zip", zip);
  // Inflating stops early: libzip reports it at the end as a CRC error.
  const std::string message = test::parse_error_message([&] { read_zip_member(dir / "a.zip", "a.bin"); });
  EXPECT_EQ(message.rfind((dir / "a.zip").string() + ": member 'a.bin': ", 0), 0u) << message;
  EXPECT_TRUE(message.find("truncated") != std::string::npos || message.find("CRC error") != std::string::npos)
      << message;
}

TEST(ZipArchive, unsafe_member_names_are_refused_and_safe_ones_accepted) {
  for (const char* name : {"../../x", "/etc/x", "a/../b", "C:\\x", "c:x", "a\\b", "a//b", "", ".", "..", "./a",
                           "a/./b", "a/..", "dir//", "/", "a\nb", "a\x7f"}) {
    EXPECT_FALSE(is_safe_member_name(name)) << '"' << name << '"';
  }
  for (const char* name : {"a/b.stl", "dir/", "femur_r.stl", "a.b/c..d/e", "...", "subj006/low/sequence2/IM1",
                           "1.2.840.113619.2.55.3", "C-x", "ab:c"}) {
    EXPECT_TRUE(is_safe_member_name(name)) << '"' << name << '"';
  }
}

TEST(ZipArchive, a_member_with_an_unsafe_name_is_listed_as_stored_but_never_read) {
  const ScratchDirectory dir;
  write_zip(dir / "evil.zip", {stored("../../x", "escaped"), stored("/etc/x", "absolute"), stored("a/../b", "dotdot"),
                               stored("C:\\x", "drive"), stored("a\\b", "backslash"), stored("a//b", "empty"),
                               stored("ok.txt", "fine")});
  const std::vector<ZipMember> members = list_zip_members(dir / "evil.zip");
  ASSERT_EQ(members.size(), 7u);
  EXPECT_EQ(members[0].name, "../../x");
  EXPECT_EQ(members[3].name, "C:\\x");
  for (std::size_t i = 0; i + 1 < members.size(); ++i) {
    const std::string& name = members[i].name;
    EXPECT_FALSE(is_safe_member_name(name)) << name;
    const std::string expected = (dir / "evil.zip").string() + ": member '" + name +
                                 "': unsafe member name (absolute, or with '..', '\\' or a drive letter)";
    EXPECT_EQ(test::parse_error_message([&] { read_zip_member(dir / "evil.zip", name); }), expected);
    EXPECT_EQ(test::parse_error_message([&] { read_zip_member_head(dir / "evil.zip", name, 4); }), expected);
  }
  EXPECT_EQ(read_zip_member(dir / "evil.zip", "ok.txt"), "fine");
}

TEST(ZipArchive, an_archive_replaced_on_disk_is_read_afresh_even_with_the_same_size_and_time) {
  const ScratchDirectory dir;
  write_zip(dir / "a.zip", {stored("a.txt", "first")});
  EXPECT_EQ(read_zip_member(dir / "a.zip", "a.txt"), "first");
  const fs::file_time_type time = fs::last_write_time(dir / "a.zip");
  // Renamed over it (a new file), with the same size and modification time,
  // as a copy that keeps times or a coarse file-system clock gives.
  write_zip(dir / "b.zip", {stored("a.txt", "other")});
  ASSERT_EQ(fs::file_size(dir / "b.zip"), fs::file_size(dir / "a.zip"));
  fs::last_write_time(dir / "b.zip", time);
  fs::rename(dir / "b.zip", dir / "a.zip");
  EXPECT_EQ(read_zip_member(dir / "a.zip", "a.txt"), "other");
  // Rewritten in place (the same file), the time put back.
  write_zip(dir / "c.zip", {stored("a.txt", "third")});
  const std::string third = test::file_bytes(dir / "c.zip");
  std::ofstream(dir / "a.zip", std::ios::binary | std::ios::trunc) << third;
  fs::last_write_time(dir / "a.zip", time);
  EXPECT_EQ(read_zip_member(dir / "a.zip", "a.txt"), "third");
  // A different size.
  write_zip(dir / "a.zip", {stored("a.txt", "fourth"), stored("b.txt", "new")});
  EXPECT_EQ(list_zip_members(dir / "a.zip").size(), 2u);
  EXPECT_EQ(read_zip_member(dir / "a.zip", "b.txt"), "new");
}

TEST(ZipArchive, many_archives_read_in_turn_stay_correct_beyond_the_open_ones_kept) {
  const ScratchDirectory dir;
  std::vector<fs::path> archives;
  for (const char* name : {"a0.zip", "a1.zip", "a2.zip", "a3.zip", "a4.zip", "a5.zip", "a6.zip"}) {
    archives.push_back(dir / name);
    write_zip(archives.back(), {stored("n.txt", name)});
  }
  for (int round = 0; round < 3; ++round) {
    for (const fs::path& archive : archives) {
      EXPECT_EQ(read_zip_member(archive, "n.txt"), archive.filename().string());
    }
  }
}

TEST(ZipArchive, the_zip_extension_is_recognised_in_any_case) {
  EXPECT_TRUE(has_zip_extension("a.zip"));
  EXPECT_TRUE(has_zip_extension("DATA/subj006.ZIP"));
  EXPECT_TRUE(has_zip_extension("x.Zip"));
  EXPECT_FALSE(has_zip_extension("a.zip.gz"));
  EXPECT_FALSE(has_zip_extension("zip"));
  EXPECT_FALSE(has_zip_extension("a.zip/"));
  EXPECT_FALSE(has_zip_extension("a.7z"));
}

}  // namespace
}  // namespace vakhum
