#pragma once
// The landmark tables of the guide (Tables 4, 6, 7, 8).
//
// guide_table(N) reads tests/data/tableN.tsv, the table typed in from the
// guide (tests/data/README.md): what the tests compare with, on any clone.
//
// The seed (../shared/seed, the guide's text) is read only by the
// conformance checks of the printed-layout reader: printed_table_text(N)
// cuts the printed block out of it, from the header line above the caption
// "Table N." / "**Table N." down to the line before the caption. Tests that
// need it call VAKHUM_SKIP_OR_FAIL when it is absent.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support/guide_data.h"
#include "vakhum/landmarks/landmark_table_io.h"

namespace vakhum::test {

/// tests/data/tableN.tsv, N = 4, 6, 7 or 8.
inline std::filesystem::path guide_table_file(int number) {
  return test::test_data_dir() / ("table" + std::to_string(number) + ".tsv");
}

/// Table `number` (4, 6, 7 or 8) as typed into tests/data.
inline LandmarkTable guide_table(int number) { return read_landmark_table(guide_table_file(number)); }

inline std::filesystem::path seed_file() { return std::filesystem::path(VAKHUM_SEED_DIR) / "000_94877b2e59114233.txt"; }

inline bool seed_available() { return std::filesystem::exists(seed_file()); }

/// The printed block of Table `number` (4, 6, 7 or 8) in the seed, "" if not found.
inline std::string printed_table_text(int number) {
  std::ifstream in(seed_file(), std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  const std::string caption = "Table " + std::to_string(number) + ".";
  for (std::size_t end = 0; end < lines.size(); ++end) {
    if (lines[end].rfind(caption, 0) != 0 && lines[end].rfind("**" + caption, 0) != 0) continue;
    for (std::size_t begin = end; begin-- > 0;) {
      if (lines[begin].rfind("N\t", 0) == 0) {
        std::string text;
        for (std::size_t i = begin; i < end; ++i) text += lines[i] + "\n";
        return text;
      }
    }
  }
  return "";
}

/// The seed's printed Table `number` parsed with the printed-layout reader.
inline LandmarkTable printed_table(int number) {
  return parse_landmark_table(printed_table_text(number), "Table " + std::to_string(number));
}

}  // namespace vakhum::test
