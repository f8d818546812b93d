#pragma once
// The median of a sample: the middle value, the upper of the two middle ones
// for an even count (a robust centre, as the CT slice steps and the
// fiducials' noise estimate use it).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace vakhum {

/// 0 for an empty sample.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace vakhum
