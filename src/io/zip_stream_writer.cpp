// A stored zip archive written front to back (see zip_stream_writer.h).
#include "vakhum/io/zip_stream_writer.h"

#include <set>
#include <zlib.h>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace {

constexpr std::uint64_t zip32_limit = 0xffffffffULL;
constexpr std::uint16_t version_needed = 20;  // 2.0: folders, stored data with a descriptor
constexpr std::uint16_t flag_descriptor = 1 << 3;
constexpr std::uint16_t flag_utf8 = 1 << 11;  // names are UTF-8 (APPNOTE appendix D)
constexpr std::uint16_t dos_date_1980 = (0 << 9) | (1 << 5) | 1;

void put16(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>((v >> 8) & 0xff));
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

std::uint64_t local_bytes(const ZipStreamWriter::Member& m) { return 30 + m.name.size() + m.bytes + 16; }
std::uint64_t central_bytes(const ZipStreamWriter::Member& m) { return 46 + m.name.size(); }

}  // namespace

ZipStreamWriter::ZipStreamWriter(std::vector<Member> members) {
  if (members.size() > 0xffff) {
    throw InputError("zip stream: " + std::to_string(members.size()) + " members; at most 65535 without Zip64");
  }
  std::set<std::string> names;
  std::uint64_t offset = 0;
  for (Member& m : members) {
    if (!is_safe_member_name(m.name)) throw InputError("zip stream: unsafe member name \"" + m.name + "\"");
    if (!names.insert(m.name).second) throw InputError("zip stream: member \"" + m.name + "\" given twice");
    if (m.name.size() > 0xffff) throw InputError("zip stream: member name longer than 65535 bytes");
    if (offset > zip32_limit) break;
    State state;
    state.member = std::move(m);
    state.offset = static_cast<std::uint32_t>(offset);
    offset += local_bytes(state.member);
    members_.push_back(std::move(state));
  }
  std::uint64_t central = 0;
  for (const State& s : members_) central += central_bytes(s.member);
  if (members_.size() != members.size() || offset > zip32_limit || offset + central + 22 > zip32_limit) {
    throw InputError("zip stream: the archive would exceed 4 GiB, the limit without Zip64");
  }
  archive_bytes_ = offset + central + 22;
}

std::string ZipStreamWriter::local_header(std::size_t i) {  // APPNOTE §4.3.7
  const Member& m = members_.at(i).member;
  std::string out;
  out.reserve(30 + m.name.size());
  put32(out, 0x04034b50);
  put16(out, version_needed);
  put16(out, flag_descriptor | flag_utf8);
  put16(out, 0);  // stored
  put16(out, 0);  // time 00:00:00
  put16(out, dos_date_1980);
  put32(out, 0);  // CRC-32, sizes: in the data descriptor (flag bit 3)
  put32(out, 0);
  put32(out, 0);
  put16(out, static_cast<std::uint32_t>(m.name.size()));
  put16(out, 0);  // no extra field
  out += m.name;
  return out;
}

void ZipStreamWriter::add_data(std::size_t i, std::string_view piece) {
  State& s = members_.at(i);
  std::size_t done = 0;
  while (done < piece.size()) {  // zlib's crc32 takes a uInt length
    const std::size_t n = std::min<std::size_t>(piece.size() - done, 1u << 30);
    s.crc = static_cast<std::uint32_t>(
        crc32(s.crc, reinterpret_cast<const Bytef*>(piece.data() + done), static_cast<uInt>(n)));
    done += n;
  }
  s.written += piece.size();
}

std::string ZipStreamWriter::data_descriptor(std::size_t i) {  // APPNOTE §4.3.9
  const State& s = members_.at(i);
  if (s.written != s.member.bytes) {
    throw InputError("zip stream: member \"" + s.member.name + "\" had " + std::to_string(s.written) +
                     " bytes, " + std::to_string(s.member.bytes) + " were declared");
  }
  std::string out;
  put32(out, 0x08074b50);
  put32(out, s.crc);
  put32(out, static_cast<std::uint32_t>(s.member.bytes));
  put32(out, static_cast<std::uint32_t>(s.member.bytes));
  return out;
}

std::string ZipStreamWriter::central_directory() const {  // APPNOTE §4.3.12, §4.3.16
  std::string out;
  std::uint64_t central_size = 0;
  for (const State& s : members_) central_size += central_bytes(s.member);
  out.reserve(central_size + 22);
  for (const State& s : members_) {
    put32(out, 0x02014b50);
    put16(out, (3 << 8) | version_needed);  // made by: Unix
    put16(out, version_needed);
    put16(out, flag_descriptor | flag_utf8);
    put16(out, 0);
    put16(out, 0);
    put16(out, dos_date_1980);
    put32(out, s.crc);
    put32(out, static_cast<std::uint32_t>(s.member.bytes));
    put32(out, static_cast<std::uint32_t>(s.member.bytes));
    put16(out, static_cast<std::uint32_t>(s.member.name.size()));
    put16(out, 0);  // extra field
    put16(out, 0);  // comment
    put16(out, 0);  // disk number start
    put16(out, 0);  // internal attributes
    put32(out, 0100644u << 16);  // external attributes: a Unix regular file, 0644
    put32(out, s.offset);
    out += s.member.name;
  }
  const std::uint64_t central_offset = archive_bytes_ - central_size - 22;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint32_t>(members_.size()));
  put16(out, static_cast<std::uint32_t>(members_.size()));
  put32(out, static_cast<std::uint32_t>(central_size));
  put32(out, static_cast<std::uint32_t>(central_offset));
  put16(out, 0);  // comment length
  return out;
}

}  // namespace vakhum
