#pragma once
// Number formatting for text outputs. Fixed notation, '.' as the decimal
// point whatever the locale.

#include <charconv>
#include <cstddef>
#include <string>

namespace vakhum {

/// Appends `value` in fixed notation with exactly `decimals` decimals
/// (the CSV outputs: 6 decimals for mm, 9 for matrix entries). Correctly
/// rounded, as std::to_chars; a value that rounds to zero has no sign.
void append_fixed(std::string& out, double value, int decimals);

/// The same text written at `destination`, which must have room for
/// max_fixed_chars bytes; returns the end of the text. For tight loops that
/// build a row in a local buffer.
inline constexpr std::size_t max_fixed_chars = 400;
char* write_fixed(char* destination, double value, int decimals);

/// Fixed notation with at least `min_decimals` decimals and as many more as
/// are needed for the text to read back as exactly `value`. The canonical
/// form of numbers in PGD and landmark files: 0.01 with min 3 -> "0.010",
/// 1.057835 with min 6 -> "1.057835", 1/3 -> "0.3333333333333333".
std::string format_exact(double value, int min_decimals);

/// Shortest text that reads back as exactly `value` ("132.053", "-0.5").
std::string format_shortest(double value);

/// Appends the shortest text that reads back as exactly `value`, a float or
/// a double (no "-0"): the writers of the text surface formats print
/// millions of them.
template <class Number>
void append_shortest(std::string& text, Number value) {
  if (value == 0) value = 0;
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  text.append(digits, result.ptr);
}

/// Fixed notation rounded to `max_decimals`, trailing zeros dropped:
/// (132.053, 6) -> "132.053", (-5.99e-16, 6) -> "0", (2.0, 6) -> "2".
/// For computed coordinates, whose last bits are rounding noise.
std::string format_rounded(double value, int max_decimals);

}  // namespace vakhum
