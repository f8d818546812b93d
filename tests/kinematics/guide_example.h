#pragma once
// The §6.2-6.3 example as PGD text, built from tests/data/guide_example_6_2_6_3.tsv:
// URPRTH and a 174-frame DOFRTH whose frames 1, 2, 173 and 174 are the rows
// the guide prints (the rows in between, which the guide elides, repeat
// frame 2). The lines are the guide's, character for character.

#include <string>
#include <vector>

#include "../test_support/guide_data.h"

namespace vakhum::test {

inline std::string guide_example_pgd() {
  const test::GuideQuantities& example = test::guide_example_6_2_6_3();
  const auto joined = [&](const std::string& name) {
    std::string line;
    for (const std::string& value : example.at(name).text) {
      if (!line.empty()) line += ' ';
      line += value;
    }
    return line;
  };
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string&&.
  std::string text = "!URPRTH ";
  text += joined("URPRTH.header");
  text += '\n';
  text += joined("URPRTH");
  text += "\n!DOFRTH ";
  text += joined("DOFRTH.header");
  text += ';';
  text += joined("DOFRTH.frames");
  text += "; ";
  text += joined("DOFRTH.interval_s");
  text += "; ";
  text += joined("DOFRTH.start");
  text += '\n';
  const int frames = static_cast<int>(example.values("DOFRTH.frames", 1)[0]);
  for (int frame = 1; frame <= frames; ++frame) {
    const int printed = frame == 1 || frame >= frames - 1 ? frame : 2;
    std::string row = "DOFRTH.";
    row += std::to_string(printed);
    text += ' ';
    text += joined(row);
    text += '\n';
  }
  return text;
}

}  // namespace vakhum::test
