// libFuzzer harness: zip archives read in place (io/zip_archive.h,
// io/input_file.h). The input is written as an archive, then: its members
// are listed (list_zip_members) and read (read_zip_member, whole and the
// head), and the archive is listed as a folder (list_input_files) and each
// file found is read through the input layer (read_file), as every reader does.
#include <algorithm>

#include "fuzz_support.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/zip_archive.h"

namespace {

// Members read per input: enough for every path through the reader, few
// enough that an archive of thousands of empty members stays fast.
constexpr std::size_t max_members_read = 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  // A new name for every input: the open-archive cache is keyed by path,
  // and this harness must not depend on its staleness checks.
  static std::size_t count = 0;
  const std::filesystem::path previous = fuzz::scratch_folder() / ("input" + std::to_string(count) + ".zip");
  std::filesystem::remove(previous);
  const std::filesystem::path archive =
      fuzz::write_input(fuzz::as_text(data, size), "input" + std::to_string(++count) + ".zip");

  fuzz::accept_input_errors([&] {
    const std::vector<vakhum::ZipMember> members = vakhum::list_zip_members(archive);
    for (std::size_t i = 0; i < std::min(members.size(), max_members_read); ++i) {
      const vakhum::ZipMember& member = members[i];
      fuzz::accept_input_errors([&] {
        const std::string head = vakhum::read_zip_member_head(archive, member.name, 64);
        const std::string bytes = vakhum::read_zip_member(archive, member.name);
        // By name: with two members of one name, the first is read.
        const bool unique = std::count_if(members.begin(), members.end(), [&](const vakhum::ZipMember& other) {
                              return other.name == member.name;
                            }) == 1;
        if (unique && bytes.size() != member.size) {
          fuzz::fail("read_zip_member: " + std::to_string(bytes.size()) + " bytes read, the directory says " +
                     std::to_string(member.size));
        }
        if (bytes.size() > vakhum::max_member_bytes) fuzz::fail("read_zip_member: a member beyond max_member_bytes");
        if (bytes.compare(0, head.size(), head) != 0 || head.size() != std::min<std::size_t>(bytes.size(), 64)) {
          fuzz::fail("read_zip_member_head: not the first bytes of the member");
        }
      });
    }
  });
  fuzz::accept_input_errors([&] {
    const vakhum::InputListing listing = vakhum::list_input_files(archive);
    for (std::size_t i = 0; i < std::min(listing.files.size(), max_members_read); ++i) {
      fuzz::accept_input_errors([&] { (void)vakhum::read_file(listing.files[i]); });
    }
  });
  return 0;
}
