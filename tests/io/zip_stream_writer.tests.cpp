// The streamed zip read back by libzip (io/zip_archive.h), an independent reader.
#include "vakhum/io/zip_stream_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace {

TEST(ZipStreamWriter, writes_an_archive_of_the_announced_length_that_libzip_reads) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"DATA/vakhum_stl/x.zip/femur_r.stl", std::string(100000, 's')},
      {"DOC/empty.txt", ""},
      {"DATA/t.pgd", "TRIAL walking\n"}};
  std::vector<ZipStreamWriter::Member> members;
  for (const auto& [name, bytes] : files) members.push_back({name, bytes.size()});
  ZipStreamWriter zip(members);
  std::string archive;
  for (std::size_t i = 0; i < files.size(); ++i) {
    archive += zip.local_header(i);
    const std::string& bytes = files[i].second;
    for (std::size_t at = 0; at < bytes.size(); at += 30000) {  // in pieces
      const std::string_view piece = std::string_view(bytes).substr(at, 30000);
      zip.add_data(i, piece);
      archive += piece;
    }
    archive += zip.data_descriptor(i);
  }
  archive += zip.central_directory();
  EXPECT_EQ(archive.size(), zip.archive_bytes());

  const auto path = std::filesystem::temp_directory_path() / "vakhum_zip_stream_test.zip";
  std::ofstream(path, std::ios::binary) << archive;
  ASSERT_EQ(list_zip_members(path).size(), files.size());
  for (const auto& [name, bytes] : files) EXPECT_EQ(read_zip_member(path, name), bytes) << name;
  std::filesystem::remove(path);
}

TEST(ZipStreamWriter, refuses_unsafe_and_repeated_names_and_a_wrong_length) {
  EXPECT_THROW(ZipStreamWriter({{"../x", 1}}), InputError);
  EXPECT_THROW(ZipStreamWriter({{"/etc/x", 1}}), InputError);
  EXPECT_THROW(ZipStreamWriter({{"a", 1}, {"a", 2}}), InputError);
  EXPECT_THROW(ZipStreamWriter({{"big", 0x100000000ULL}}), InputError);
  ZipStreamWriter zip({{"a", 3}});
  zip.local_header(0);
  zip.add_data(0, "ab");
  EXPECT_THROW(zip.data_descriptor(0), InputError);
}

}  // namespace
}  // namespace vakhum
