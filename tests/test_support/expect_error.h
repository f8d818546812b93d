#pragma once
// The error checks the tests share: the work must throw the error type,
// and its message must answer the three questions of io/parse_error.h
// (which file, where in it, what was expected).
//
//   test::expect_parse_error([&] { read_surf(path); }, path, 12, "Triangles 1000000 declared");
//   EXPECT_EQ(test::parse_error_line([&] { parse_trc(text, "bad.trc"); }, "bad.trc", "NumFrames"), 3u);
//   EXPECT_EQ(test::parse_error_message([&] { read_zip_member(zip, "x"); }), zip + ": ...");
//   test::expect_input_error([&] { bake_vertices(...); }, "has no DOF record");
//   test::replaced_once(good_text, "nRows=2", "nRows=two")

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "vakhum/io/parse_error.h"

namespace vakhum::test {

/// `text` with its first `from` replaced by `to`: a good file damaged in one place.
inline std::string replaced_once(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The line of the ParseError that `work` throws, after checking that it
/// names `file` and that its message begins with "FILE:" and holds
/// `words`; a test failure (and 0) when it throws none.
template <class Work>
std::size_t parse_error_line(Work work, const std::filesystem::path& file, std::string_view words) {
  try {
    work();
  } catch (const ParseError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.file(), file.string());
    EXPECT_EQ(what.rfind(file.string() + ":", 0), 0u) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
    return error.line();
  }
  ADD_FAILURE() << "expected a ParseError from " << file << " with '" << words << "'";
  return 0;
}

/// parse_error_line, and the error is at `line` (0: about the whole file, or
/// at a byte offset the message gives).
template <class Work>
void expect_parse_error(Work work, const std::filesystem::path& file, std::size_t line, std::string_view words) {
  EXPECT_EQ(parse_error_line(work, file, words), line) << "the line of the ParseError with '" << words << "'";
}

/// The message of the ParseError that `work` throws; "" when it throws none.
template <class Work>
std::string parse_error_message(Work work) {
  try {
    work();
  } catch (const ParseError& error) {
    return error.what();
  }
  return "";
}

/// `work` throws an InputError whose message holds `words`.
template <class Work>
void expect_input_error(Work work, std::string_view words) {
  try {
    work();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    return;
  }
  ADD_FAILURE() << "expected an InputError with '" << words << "'";
}

}  // namespace vakhum::test
