// Registration tables (guide §6.4, Table 3): the printed layout and the TSV
// of docs/registration-table.md.
#include "vakhum/skeleton/registration_table.h"

#include <algorithm>
#include <map>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/skeleton/bone_names.h"

namespace vakhum {
namespace {

// Table 3 prints 4 subjects; a wider table is fine, an absurd one is refused.
constexpr std::size_t max_table3_fields = 3 * 256 + 8;

std::string segment_list() {
  std::string list;
  for (const auto s : table3_segments) {
    if (!list.empty()) list += ' ';
    list += s;
  }
  return list;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : scanner_(text), name_(name) {}

  RegistrationTable parse() {
    std::string_view line;
    while (next(line)) {
      if (ascii_lower(fields_[0]) == "subject") return parse_tsv();
      return parse_printed();
    }
    throw ParseError(name_, 0, "empty file: expected Table 3 (a line of subject names) or a TSV header "
                               "'subject segment tx ty tz dx dy dz'");
  }

 private:
  // The next line with content, its fields in fields_/count_.
  bool next(std::string_view& line) {
    while (scanner_.next(line)) {
      const std::string_view content = without_comment(line);
      count_ = split_fields(content, fields_.data(), fields_.size());
      if (count_ == 0) continue;
      if (count_ > fields_.size()) {
        fail("too many fields (" + std::to_string(count_) + "), at most " + std::to_string(fields_.size()));
      }
      return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(name_, scanner_.line_number(), what); }

  Eigen::Vector3d vector_at(std::size_t first) const {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const std::string_view token = fields_[first + static_cast<std::size_t>(i)];
      if (!parse_number(token, v[i])) {
        fail("expected a number in field " + std::to_string(first + static_cast<std::size_t>(i) + 1) + ", found '" +
             std::string(token) + "'");
      }
    }
    return v;
  }

  std::string segment_at(std::string_view text) const {
    const std::string key = table3_segment_key(text);
    if (key.empty()) fail("the segment name '" + std::string(text) + "' is not a Table 3 segment; expected one of " + segment_list());
    return key;
  }

  void add(SegmentRegistration entry) {
    const std::string key = entry.subject + "/" + entry.segment;
    const auto [it, inserted] = first_line_.emplace(key, scanner_.line_number());
    if (!inserted) {
      fail("second entry for subject " + entry.subject + ", segment " + entry.segment + " (first at line " +
           std::to_string(it->second) + ")");
    }
    table_.entries.push_back(std::move(entry));
  }

  // subject segment tx ty tz dx dy dz
  RegistrationTable parse_tsv() {
    static constexpr std::array<std::string_view, 8> header = {"subject", "segment", "tx", "ty", "tz", "dx", "dy", "dz"};
    if (count_ != header.size() ||
        !std::equal(header.begin(), header.end(), fields_.begin(), [](std::string_view h, std::string_view f) { return h == ascii_lower(f); })) {
      fail("expected the TSV header 'subject segment tx ty tz dx dy dz'");
    }
    std::string_view line;
    while (next(line)) {
      if (count_ != header.size()) {
        fail("expected 8 fields (subject segment tx ty tz dx dy dz), found " + std::to_string(count_));
      }
      SegmentRegistration entry;
      entry.subject = subject_key(fields_[0]);
      entry.segment = segment_at(fields_[1]);
      entry.theta = vector_at(2);
      entry.translation = vector_at(5);
      add(std::move(entry));
    }
    return std::move(table_);
  }

  // Table 3 as printed: subjects, then "(mm)" and "(deg)" lines per segment.
  RegistrationTable parse_printed() {
    std::vector<std::string> subjects;
    for (std::size_t i = 0; i < count_; ++i) subjects.push_back(subject_key(fields_[i]));
    const std::size_t header_line = scanner_.line_number();
    struct Pending {
      std::string segment;
      bool has_mm = false, has_deg = false;
      std::vector<SegmentRegistration> entries;
      std::size_t line = 0;
    } pending;
    const auto finish = [&] {
      if (pending.entries.empty()) return;
      if (!pending.has_mm || !pending.has_deg) {
        throw ParseError(name_, pending.line, "segment " + pending.segment + " has no " +
                                                  (pending.has_mm ? "(deg)" : "(mm)") + " line");
      }
      for (auto& entry : pending.entries) add(std::move(entry));
      pending = Pending{};
    };
    std::string_view line;
    while (next(line)) {
      std::size_t unit = 0;
      while (unit < count_ && fields_[unit] != "(mm)" && fields_[unit] != "(deg)") ++unit;
      if (unit == count_) fail("expected a '(mm)' or '(deg)' line of segment " + segment_list());
      const bool mm = fields_[unit] == "(mm)";
      if (count_ - unit - 1 != 3 * subjects.size()) {
        fail("expected 3 numbers for each of the " + std::to_string(subjects.size()) + " subjects of line " +
             std::to_string(header_line) + " (" + std::to_string(3 * subjects.size()) + "), found " +
             std::to_string(count_ - unit - 1));
      }
      std::string label;
      for (std::size_t i = 0; i < unit; ++i) {
        if (i > 0) label += ' ';
        label += fields_[i];
      }
      const bool continues = label.empty() && !pending.entries.empty() && (mm ? !pending.has_mm : !pending.has_deg);
      if (!continues) {
        finish();
        if (label.empty()) fail("expected the segment name before " + std::string(fields_[unit]));
        pending.segment = segment_at(label);
        pending.line = scanner_.line_number();
        for (const std::string& subject : subjects) pending.entries.push_back({subject, pending.segment, {}, {}});
      } else if (!label.empty()) {
        fail("segment " + pending.segment + " from line " + std::to_string(pending.line) + " still lacks its " +
             (mm ? "(mm)" : "(deg)") + " line, found '" + label + "'");
      }
      if (mm ? pending.has_mm : pending.has_deg) {
        fail("second " + std::string(fields_[unit]) + " line for segment " + pending.segment);
      }
      (mm ? pending.has_mm : pending.has_deg) = true;
      for (std::size_t s = 0; s < subjects.size(); ++s) {
        (mm ? pending.entries[s].translation : pending.entries[s].theta) = vector_at(unit + 1 + 3 * s);
      }
    }
    finish();
    if (table_.entries.empty()) throw ParseError(name_, header_line, "the table has subjects but no segment lines");
    return std::move(table_);
  }

  LineScanner scanner_;
  std::string name_;
  std::array<std::string_view, max_table3_fields> fields_{};
  std::size_t count_ = 0;
  RegistrationTable table_;
  std::map<std::string, std::size_t> first_line_;
};

}  // namespace

std::string table3_segment_key(std::string_view name) {
  std::string side;
  std::string part;
  for (const std::string& token : name_tokens(name)) {
    if (token == "r" || token == "right") {
      side = "right_";
    } else if (token == "l" || token == "left") {
      side = "left_";
    } else if (token == "pelvis" || token == "pelvic") {
      part = "pelvis";
    } else if (token == "thigh" || token == "patella" || token == "shank" || token == "foot") {
      part = token;
    } else {
      return "";
    }
  }
  if (part == "pelvis") return side.empty() ? part : "";
  if (part.empty() || side.empty()) return "";
  return side + part;
}

std::string subject_key(std::string_view name) {
  std::string key = ascii_lower(trim(name));
  std::size_t digits = 0;
  if (key.rfind("subject", 0) == 0) {
    digits = 7;
  } else if (key.rfind("subj", 0) == 0) {
    digits = 4;
  } else if (key.rfind('s', 0) == 0) {
    digits = 1;
  }
  const std::string number = key.substr(digits);
  if (number.empty() || number.size() > 6 || number.find_first_not_of("0123456789") != std::string::npos) return key;
  const std::string trimmed = number.substr(std::min(number.find_first_not_of('0'), number.size() - 1));
  return "subject" + std::string(trimmed.size() < 3 ? 3 - trimmed.size() : 0, '0') + trimmed;
}

RegistrationTable parse_registration_table(std::string_view text, const std::string& name) {
  return Parser(text, name).parse();
}

RegistrationTable read_registration_table(const std::filesystem::path& path) {
  return parse_registration_table(read_file(path), path.string());
}

std::string format_registration_table_tsv(const RegistrationTable& table) {
  std::string out = "# theta_CT (deg) and d_CT (mm) of Eq. 9 (guide §6.4, Table 3)\n"
                    "subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\n";
  for (const SegmentRegistration& e : table.entries) {
    out += e.subject + "\t" + e.segment;
    for (const Eigen::Vector3d* v : {&e.theta, &e.translation}) {
      for (int i = 0; i < 3; ++i) {
        out += '\t';
        out += format_shortest((*v)[i]);
      }
    }
    out += "\n";
  }
  return out;
}

void write_registration_table_tsv(const RegistrationTable& table, const std::filesystem::path& path) {
  write_file_atomically(path, format_registration_table_tsv(table));
}

const SegmentRegistration* find_registration(const RegistrationTable& table, std::string_view subject,
                                             std::string_view segment) {
  const std::string s = subject_key(subject);
  const std::string g = table3_segment_key(segment);
  for (const SegmentRegistration& e : table.entries) {
    if (e.subject == s && e.segment == g) return &e;
  }
  return nullptr;
}

std::vector<std::string> table_subjects(const RegistrationTable& table) {
  std::vector<std::string> subjects;
  for (const SegmentRegistration& e : table.entries) {
    if (std::find(subjects.begin(), subjects.end(), e.subject) == subjects.end()) subjects.push_back(e.subject);
  }
  return subjects;
}

std::string choose_subject(const RegistrationTable& table, std::string_view requested, const std::string& file) {
  const std::vector<std::string> subjects = table_subjects(table);
  if (subjects.empty()) throw InputError(file + ": the registration table holds no subject");
  std::string list;
  for (const std::string& s : subjects) list += " " + s;
  if (requested.empty()) {
    if (subjects.size() == 1) return subjects.front();
    throw InputError(file + " holds several subjects (" + list.substr(1) + "): choose one with --subject");
  }
  const std::string key = subject_key(requested);
  if (std::find(subjects.begin(), subjects.end(), key) == subjects.end()) {
    const std::string spelled = key == requested ? std::string() : " (given as " + std::string(requested) + ")";
    throw InputError(file + ": no subject " + key + spelled + " in the registration table; its subjects:" + list);
  }
  return key;
}

}  // namespace vakhum
