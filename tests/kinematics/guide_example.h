#pragma once
// The §6.2-6.3 example as PGD text: URPRTH and a 174-frame DOFRTH whose
// frames 1, 2, 173 and 174 are the rows the guide prints (the rows in
// between, which the guide elides, repeat frame 2).

#include <string>

namespace vakhum::testing {

inline std::string guide_example_pgd() {
  std::string text = "!URPRTH -3 -2\n1.057835 -13.833795 2.395315 -46.152181 -521.877798 98.028080\n";
  text += "!DOFRTH -3 -2;174; 0.010; 3.020\n";
  text += " 6.112831 -7.009994 22.348749 115.525369 -485.816173 73.284135\n";
  for (int frame = 2; frame <= 172; ++frame) {
    text += " 6.134987 -6.881068 21.554710 121.827937 -485.868031 74.007106\n";
  }
  text += " 7.180192 -8.968958 -5.947205 1701.579097 -518.151016 69.901975\n";
  text += " 6.644667 -9.409499 -5.690935 1714.160635 -520.214528 71.098829\n";
  return text;
}

}  // namespace vakhum::testing
