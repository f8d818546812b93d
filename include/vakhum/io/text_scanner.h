#pragma once
// Line and field scanning for the text formats (PGD, landmark tables).
// Works on a string_view of the whole file: no copies, no allocation.
// Accepts LF, CRLF and lone CR line endings; fields are separated by runs
// of spaces and/or tabs.

#include <charconv>
#include <cstddef>
#include <string_view>

namespace vakhum {

class LineScanner {
 public:
  explicit LineScanner(std::string_view text) : text_(text) {}

  /// Sets `line` to the next line without its ending; false at the end.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned by next().
  std::size_t line_number() const { return line_number_; }
  /// Byte offset of the start of the next line.
  std::size_t position() const { return position_; }
  /// Continues at byte `position`, which starts line `line_number` + 1
  /// (for readers that scan a block of lines by hand).
  void resume_at(std::size_t position, std::size_t line_number) {
    position_ = position;
    line_number_ = line_number;
  }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
};

/// Removes leading and trailing spaces and tabs.
std::string_view trim(std::string_view text);

/// The line before its first '#' (a comment), trimmed.
std::string_view without_comment(std::string_view line);

/// Splits at runs of spaces and tabs. Stores at most `capacity` fields in `fields` and
/// returns how many fields the line has (which may exceed `capacity`).
std::size_t split_fields(std::string_view line, std::string_view* fields, std::size_t capacity);

/// Parses a whole token as a finite decimal number ("12", "-3.5", "1e-3",
/// "+2.0"). False for anything else, NaN and infinities included.
bool parse_number(std::string_view token, double& value);

/// The finite decimal number that begins at `first` (as parse_number reads
/// one): the end of its characters, or nullptr when none begins there.
const char* scan_number(const char* first, const char* last, double& value);

/// std::from_chars for a double (chars_format::general), with a fast path
/// for the decimals that make up most of a text file ("-12.345678",
/// "1.234568e+01": optional '-', at most 19 digits, an exponent of at most
/// 3 digits). Their digits as an integer m <= 2^53 times or divided by
/// 10^k, k <= 22, is one correctly rounded IEEE operation on two exact
/// doubles (Clinger 1990, "How to read floating point numbers
/// accurately"): the same value from_chars gives. 17 to 19 digits go
/// through the 80-bit long double where it is that format (one rounding to
/// 64 bits, then to 53, exact halfway cases excepted; text_scanner.cpp).
/// Anything else goes to from_chars.
std::from_chars_result scan_double(const char* first, const char* last, double& value);

/// Parses a whole token as a non-negative integer.
bool parse_count(std::string_view token, std::size_t& value);

}  // namespace vakhum
