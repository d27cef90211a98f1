// Quantiles of a sorted sample: how calibration summarises one (the tour
// model's residuals, profile_yaml.hpp) and a prediction interval reads one
// back or reports its own draws (tools/runs/prediction_interval.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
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

// An interval [low, high] read from draws that were summed in floating
// point, moved outward by the rounding such sums carry (1e-9 relative): an
// outcome equal to an end in exact arithmetic lies inside. That is common
// where runs are nearly deterministic (on a map whose legs all plan to
// completion at once, the simulated completion is the draws' floor).
inline std::array<double, 2> rounded_outward(double low, double high) {
  constexpr double kRounding = 1e-9;
  return {low - kRounding * std::abs(low), high + kRounding * std::abs(high)};
}

}  // namespace courier
