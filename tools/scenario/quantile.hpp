// Quantiles of a sorted sample: how calibration summarises one (the tour
// model's residuals, profile_yaml.hpp) and a prediction interval reads one
// back or reports its own draws (tools/runs/prediction_interval.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace courier {

// The value at quantile q in [0, 1] of `sorted` (increasing, not empty),
// linearly between neighbours.
inline double at_quantile(std::span<const double> sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto lo = std::min(static_cast<std::size_t>(at), sorted.size() - 1);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace courier
