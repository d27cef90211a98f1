#include "tools/experiments/estimate.hpp"

#include <cmath>

namespace courier {

namespace {
constexpr double z95 = 1.959963984540054;
}

Estimate ratio_of_means(std::span<const double> y, std::span<const double> x) {
  double sy = 0, sx = 0;
  for (std::size_t i = 0; i < y.size(); ++i) sy += y[i], sx += x[i];
  if (sx == 0) return {0, 0};
  const double r = sy / sx;
  const auto n = static_cast<double>(y.size());
  if (y.size() < 2) return {r, 0};
  double ss = 0;
  for (std::size_t i = 0; i < y.size(); ++i) ss += (y[i] - r * x[i]) * (y[i] - r * x[i]);
  const double xbar = sx / n;
  return {r, z95 * std::sqrt(ss / (n * (n - 1))) / xbar};
}

Estimate mean_of(std::span<const double> values) {
  if (values.empty()) return {0, 0};
  double s = 0;
  for (double v : values) s += v;
  const double mean = s / static_cast<double>(values.size());
  return {mean, z95 * standard_deviation(values) / std::sqrt(static_cast<double>(values.size()))};
}

double standard_deviation(std::span<const double> values) {
  if (values.size() < 2) return 0;
  double s = 0;
  for (double v : values) s += v;
  const double mean = s / static_cast<double>(values.size());
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

}  // namespace courier
