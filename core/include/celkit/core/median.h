#pragma once
// The upper median of a list: the element at n / 2 in sorted order (for an even n, the larger of
// the two middle ones), found by a partial sort of the copy it is given. Pass an rvalue when the
// list is not needed again.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace celkit {

// `values` must not be empty.
template <typename T>
T upper_median(std::vector<T> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace celkit
