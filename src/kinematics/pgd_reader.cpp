// PGD reader: the grammar of docs/pgd-format.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>

#include "vakhum/io/gzip.h"
#include "vakhum/io/mapped_file.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/kinematics/pgd.h"

namespace vakhum {
namespace {

enum class Section { cal, urp, popurp, dof, other };

struct Tag {
  Section section;
  std::string code;  // landmark or segment code
};

Tag classify(std::string_view tag) {
  if (tag.size() > 6 && tag.substr(0, 6) == "POPURP") return {Section::popurp, std::string(tag.substr(6))};
  if (tag.size() > 3) {
    const auto head = tag.substr(0, 3);
    const std::string code(tag.substr(3));
    if (head == "CAL") return {Section::cal, code};
    if (head == "URP") return {Section::urp, code};
    if (head == "DOF") return {Section::dof, code};
  }
  return {Section::other, std::string(tag)};
}

class PgdParser {
 public:
  PgdParser(std::string_view text, const std::string& name) : text_(text), scanner_(text), name_(name) {}

  Trial parse() {
    Trial trial;
    std::string_view line;
    bool have_line = next_content_line(line);
    // Is this a PGD file at all? Checked on the preamble and the first
    // record only, so that the DOF rows keep their fast path.
    if (!have_line) {
      fail(1, std::string("not a PGD file: expected a '!' record, found ") +
                  (text_.empty() ? "an empty file" : "only blank lines"));
    }
    const std::size_t first_line = scanner_.line_number();
    const std::string first_text(line.substr(0, 40));
    while (have_line && line.front() != '!') {
      check_text(line);
      trial.preamble.emplace_back(line);
      have_line = next_content_line(line);
    }
    if (!have_line) {
      fail(first_line, "not a PGD file: expected a '!' record (!CAL, !URP, !DOF ...), found '" + first_text + "'");
    }
    check_first_record(line);
    while (have_line) {
      have_line = parse_record(line, trial);
    }
    return trial;
  }

 private:
  // A line before the first record is text: a binary file renamed .pgd
  // stops here, not after pages of "preamble".
  void check_text(std::string_view line) const {
    for (const char c : line) {
      const auto byte = static_cast<unsigned char>(c);
      if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", byte);
        fail(scanner_.line_number(), std::string("not a PGD file: binary data (byte ") + hex +
                                         ") where text or a '!' record was expected");
      }
    }
  }

  // The first record's tag is letters and digits (CALRIT, URPRTH, DOFRTH).
  void check_first_record(std::string_view line) const {
    const std::string_view after_bang = line.substr(1);
    const std::size_t end = std::min(after_bang.find_first_of(" \t;"), after_bang.size());
    const std::string_view tag = after_bang.substr(0, end);
    const bool plain = !tag.empty() && std::all_of(tag.begin(), tag.end(), [](char c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!plain) {
      check_text(line);
      fail(scanner_.line_number(), "not a PGD file: expected a record tag of letters and digits after '!' "
                                   "(!CALRIT, !URPRTH, !DOFRTH), found '!" + std::string(tag.substr(0, 40)) + "'");
    }
  }

  // Next non-blank line, trailing blanks removed.
  bool next_content_line(std::string_view& line) {
    while (scanner_.next(line)) {
      const auto trimmed = trim(line);
      if (!trimmed.empty()) {
        line = line.substr(0, line.find_last_not_of(" \t") + 1);
        return true;
      }
    }
    return false;
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw ParseError(name_, line, what); }

  // Reads `count` numbers from a data line of record `record_tag`.
  void read_numbers(std::string_view line, std::size_t count, double* out, const std::string& record_tag) {
    std::string_view fields[8];
    const std::size_t n = split_fields(line, fields, 8);
    if (n != count) {
      fail(scanner_.line_number(), "record !" + record_tag + ": expected " + std::to_string(count) +
                                       " numbers on this line, found " + std::to_string(n) + " fields");
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!parse_number(fields[i], out[i])) {
        fail(scanner_.line_number(), "record !" + record_tag + ": field " + std::to_string(i + 1) + " '" +
                                         std::string(fields[i]) + "' is not a finite number");
      }
    }
  }

  // The fast path of DOF blocks (most of a PGD file's bytes): one pass over
  // a line "  n n n n n n<end>" from byte `position`. On success stores the
  // numbers, moves `position` past the line end and returns true; returns
  // false, leaving `position`, for anything else.
  bool scan_plain_row(std::size_t& position, double six[6]) const {
    const char* p = text_.data() + position;
    const char* const end = text_.data() + text_.size();
    const auto skip_blanks = [&] {
      while (p != end && (*p == ' ' || *p == '\t')) ++p;
    };
    skip_blanks();
    for (int i = 0; i < 6; ++i) {
      if (p != end && *p == '+') ++p;
      const auto [next, error] = scan_double(p, end, six[i]);
      if (error != std::errc() || !std::isfinite(six[i])) return false;
      p = next;
      if (p != end && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') return false;
      skip_blanks();
    }
    if (p != end) {
      if (*p == '\r') {
        ++p;
        if (p != end && *p == '\n') ++p;
      } else if (*p == '\n') {
        ++p;
      } else {
        return false;
      }
    }
    position = static_cast<std::size_t>(p - text_.data());
    return true;
  }

  // Large DOF blocks that are nothing but `count` plain rows are read in
  // parallel (io/parallel.h): the bytes up to the next record are cut at
  // line ends into one part per thread, each read with scan_plain_row.
  // Anything else (a blank line, a bad field, a wrong number of rows) leaves
  // `rows` empty and returns false, and the sequential loop reads the block
  // and names any problem.
  bool read_plain_block_in_parallel(std::size_t& position, std::size_t count, std::vector<double>& rows) const {
    const std::size_t threads = count < 20000 ? 1 : default_thread_count();
    if (threads < 2) return false;
    std::size_t end = position;  // where the next record ("!" at a line start) begins
    while (end < text_.size()) {
      const void* bang = std::memchr(text_.data() + end, '!', text_.size() - end);
      if (bang == nullptr) {
        end = text_.size();
        break;
      }
      const auto at = static_cast<std::size_t>(static_cast<const char*>(bang) - text_.data());
      if (text_[at - 1] == '\n' || text_[at - 1] == '\r') {
        end = at;
        break;
      }
      end = at + 1;
    }
    std::vector<std::size_t> cuts{position};  // part p: bytes [cuts[p], cuts[p + 1])
    for (std::size_t p = 1; p < threads; ++p) {
      const std::size_t at = std::max(cuts.back(), position + (end - position) * p / threads);
      const void* newline = std::memchr(text_.data() + at, '\n', end - at);
      if (newline == nullptr) break;
      cuts.push_back(static_cast<std::size_t>(static_cast<const char*>(newline) - text_.data()) + 1);
    }
    cuts.push_back(end);
    if (cuts.size() < 3) return false;

    const auto read_rows = [this](std::size_t from, std::size_t to, std::vector<double>& out) {
      double six[6];
      while (from < to) {
        if (!scan_plain_row(from, six)) return false;
        for (const double value : six) out.push_back(value);
      }
      return from == to;
    };
    const std::size_t parts = cuts.size() - 1;
    std::vector<std::vector<double>> part_rows(parts);
    std::vector<char> part_ok(parts, 0);
    parallel_for(parts, parts, [&](std::size_t p, std::size_t) {
      part_rows[p].reserve(6 * ((cuts[p + 1] - cuts[p]) / 12 + 1));  // bytes, not the untrusted count
      part_ok[p] = read_rows(cuts[p], cuts[p + 1], part_rows[p]);
    });
    std::size_t values = 0;
    for (std::size_t p = 0; p < parts; ++p) {
      if (!part_ok[p]) return false;
      values += part_rows[p].size();
    }
    if (values != 6 * count) return false;
    rows.reserve(values);
    for (const auto& part : part_rows) rows.insert(rows.end(), part.begin(), part.end());
    position = end;
    return true;
  }

  void check_duplicate(const std::string& key, std::size_t line) {
    const auto [it, inserted] = first_line_.emplace(key, line);
    if (!inserted) {
      fail(line, "duplicate record !" + key + " (first defined at line " + std::to_string(it->second) + ")");
    }
  }

  // The data line that must follow a CAL or URP header.
  std::string_view single_data_line(const std::string& tag, std::size_t header_line, const char* expected) {
    std::string_view data;
    if (!next_content_line(data) || data.front() == '!') {
      fail(header_line, "record !" + tag + ": expected a line of " + expected + " after the header");
    }
    return data;
  }

  // Parses the record whose header is `line`; returns whether `line` now
  // holds the next record's header.
  bool parse_record(std::string_view& line, Trial& trial) {
    const std::size_t header_line = scanner_.line_number();
    const std::string_view after_bang = line.substr(1);
    std::size_t tag_end = 0;
    while (tag_end < after_bang.size() && after_bang[tag_end] != ' ' && after_bang[tag_end] != '\t' &&
           after_bang[tag_end] != ';') {
      ++tag_end;
    }
    const std::string tag(after_bang.substr(0, tag_end));
    const std::string_view rest = after_bang.substr(tag_end);
    if (tag.empty()) fail(header_line, "expected a record tag after '!'");
    const Tag kind = classify(tag);

    switch (kind.section) {
      case Section::cal: {
        check_duplicate(tag, header_line);
        CalRecord cal{kind.code, std::string(trim(rest)), {}};
        double xyz[3];
        read_numbers(single_data_line(tag, header_line, "3 numbers"), 3, xyz, tag);
        cal.position = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
        trial.records.emplace_back(std::move(cal));
        return expect_record_end(line, tag);
      }
      case Section::urp:
      case Section::popurp: {
        check_duplicate("URP" + kind.code, header_line);
        UrpRecord urp{kind.code, std::string(trim(rest)), kind.section == Section::popurp, {}, {}};
        double six[6];
        read_numbers(single_data_line(tag, header_line, "6 numbers"), 6, six, tag);
        urp.rotation_vector = Eigen::Vector3d(six[0], six[1], six[2]);
        urp.position = Eigen::Vector3d(six[3], six[4], six[5]);
        trial.records.emplace_back(std::move(urp));
        return expect_record_end(line, tag);
      }
      case Section::dof:
        check_duplicate(tag, header_line);
        return parse_dof(line, rest, kind.code, tag, header_line, trial);
      case Section::other: {
        RawRecord raw;
        raw.lines.emplace_back(line);
        bool more = next_content_line(line);
        while (more && line.front() != '!') {
          raw.lines.emplace_back(line);
          more = next_content_line(line);
        }
        trial.records.emplace_back(std::move(raw));
        return more;
      }
    }
    return false;
  }

  // After a CAL or URP data line: the next content line must start a record.
  bool expect_record_end(std::string_view& line, const std::string& tag) {
    if (!next_content_line(line)) return false;
    if (line.front() != '!') {
      fail(scanner_.line_number(), "record !" + tag + ": unexpected extra data line (expected the next '!' record)");
    }
    return true;
  }

  bool parse_dof(std::string_view& line, std::string_view rest, const std::string& segment, const std::string& tag,
                 std::size_t header_line, Trial& trial) {
    // <fields>;count; interval; t
    std::string_view parts[4];
    std::size_t n_parts = 0;
    std::string_view remaining = rest;
    while (true) {
      const std::size_t semicolon = remaining.find(';');
      if (n_parts == 4) fail(header_line, "record !" + tag + ": expected 3 ';'-separated fields after the tag: ;count; interval; t");
      parts[n_parts++] = remaining.substr(0, semicolon);
      if (semicolon == std::string_view::npos) break;
      remaining = remaining.substr(semicolon + 1);
    }
    if (n_parts != 4) {
      fail(header_line, "record !" + tag + ": expected the header '!" + tag + " <fields>;count; interval; t'");
    }
    DofRecord dof;
    dof.segment = segment;
    dof.header_fields = std::string(trim(parts[0]));
    std::size_t count = 0;
    if (!parse_count(trim(parts[1]), count)) {
      fail(header_line, "record !" + tag + ": frame count '" + std::string(trim(parts[1])) +
                            "' is not a non-negative integer");
    }
    if (!parse_number(trim(parts[2]), dof.interval) || dof.interval < 0.0) {
      fail(header_line, "record !" + tag + ": sampling interval '" + std::string(trim(parts[2])) +
                            "' is not a non-negative number");
    }
    if (!parse_number(trim(parts[3]), dof.third_field)) {
      fail(header_line, "record !" + tag + ": last header field '" + std::string(trim(parts[3])) +
                            "' is not a number");
    }
    // Never trust the count beyond what the file can hold: a row is at
    // least 12 bytes ("0 0 0 0 0 0\n").
    const std::size_t bytes_left = text_.size();
    dof.rows.reserve(6 * std::min(count, bytes_left / 12 + 1));
    advise_huge_pages(dof.rows.data(), dof.rows.capacity() * sizeof(double));
    double six[6];
    std::size_t position = scanner_.position();
    std::size_t line_number = scanner_.line_number();
    if (read_plain_block_in_parallel(position, count, dof.rows)) line_number += count;
    for (std::size_t row = dof.frame_count(); row < count; ++row) {
      if (!scan_plain_row(position, six)) {
        // Anything but a plain row of 6 numbers (a blank line, the next
        // record, a bad field) goes through the general path, which either
        // reads it or names the problem.
        scanner_.resume_at(position, line_number);
        if (!next_content_line(line) || line.front() == '!') {
          fail(header_line, "record !" + tag + " declares " + std::to_string(count) + " frames but only " +
                                std::to_string(row) + " rows follow (truncated DOF block)");
        }
        read_numbers(line, 6, six, tag);
        position = scanner_.position();
        line_number = scanner_.line_number();
      } else {
        ++line_number;
      }
      for (const double value : six) dof.rows.push_back(value);
    }
    scanner_.resume_at(position, line_number);
    trial.records.emplace_back(std::move(dof));
    if (!next_content_line(line)) return false;
    if (line.front() != '!') {
      fail(scanner_.line_number(), "record !" + tag + " declares " + std::to_string(count) +
                                       " frames but more rows follow");
    }
    return true;
  }

  std::string_view text_;
  LineScanner scanner_;
  const std::string& name_;
  std::map<std::string, std::size_t> first_line_;
};

}  // namespace

Trial parse_pgd(std::string_view text, const std::string& source_name) {
  if (is_gzip(text)) {  // trial.pgd.gz, or a gzipped file under the plain name
    const std::string inflated = gzip_decompress(text, max_gzip_pgd_bytes, source_name);
    return PgdParser(inflated, source_name).parse();
  }
  return PgdParser(text, source_name).parse();
}

Trial read_pgd(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parse_pgd(file.text(), path.string());
}

}  // namespace vakhum
