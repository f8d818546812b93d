#pragma once
// The one error type for bad input files. Its message answers the three
// questions a user asks: which file, where in it, and what was expected:
//   "trial.pgd:12: DOF record RTH: expected 6 numbers, found 5"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace vakhum {

class ParseError : public std::runtime_error {
 public:
  /// @param file  the input's name as the user gave it
  /// @param line  1-based line number, 0 when the error is about the whole file
  /// @param what  what was expected and what was found
  ParseError(std::string file, std::size_t line, const std::string& what);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

/// Errors about content that parses but cannot be used: a missing landmark
/// that a recipe needs, collinear points, a segment without DOF data.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vakhum
