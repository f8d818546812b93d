#pragma once
// The shortest text that reads back as exactly the same float or double
// (std::to_chars), appended without a temporary string: the writers of the
// text surface formats (ASCII STL and PLY, OBJ) print millions of them.

#include <charconv>
#include <string>

namespace vakhum {

template <class Number>
void append_shortest(std::string& text, Number value) {
  if (value == 0) value = 0;  // no "-0"
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  text.append(digits, result.ptr);
}

}  // namespace vakhum
