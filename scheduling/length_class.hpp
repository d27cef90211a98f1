// Classes of leg length d: the rule every per-class statistic shares (the
// calibrated profiles of each class, the measured legs of each class).
#pragma once

#include <cstddef>
#include <span>

namespace courier::scheduling {

// The class of a leg of d cells among classes given by increasing upper
// bounds: class c holds bounds[c-1] < d <= bounds[c], and the last class,
// bounds.size(), is open. No bounds: one class, 0.
inline std::size_t length_class(std::span<const double> bounds, double d) {
  std::size_t c = 0;
  while (c < bounds.size() && d > bounds[c]) ++c;
  return c;
}

}  // namespace courier::scheduling
