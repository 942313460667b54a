// cpsdrive::base percentiles by nearest rank: the smallest sample with at least q of the samples at or
// below it, element ceil(q n) of the sorted samples (1-based). No interpolation, so every figure is a
// value that was measured. The latency reports (can-bench, hil, cpsdrive-ecu) use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace cpsdrive::base {

// `sorted` ascending and not empty; q in [0, 1].
template <class T>
T nearest_rank(const std::vector<T>& sorted, double q) {
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(k, 1, sorted.size()) - 1];
}

}  // namespace cpsdrive::base
