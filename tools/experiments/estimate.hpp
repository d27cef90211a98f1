// Estimates with 95% confidence intervals, for calibration and comparison.
//
// Units of a batch (the worlds of a calibration, the trials of a comparison)
// are independent; the legs inside a world are not, so ratios are estimated
// over units as clusters: R = sum(y_u) / sum(x_u), a ratio of means (never a
// mean of per-leg ratios), with the delta-method standard error
//   se(R)^2 = sum((y_u - R x_u)^2) / (U (U - 1) xbar^2).
// Intervals are the normal approximation, +-1.96 se: units number in the
// hundreds or more.
#pragma once

#include <span>

namespace courier {

struct Estimate {
  double value = 0;
  double half_width = 0;  // of the 95% confidence interval
};

// The ratio of means of paired per-unit sums.
Estimate ratio_of_means(std::span<const double> y, std::span<const double> x);
// The mean of independent values.
Estimate mean_of(std::span<const double> values);
// The sample standard deviation (0 for fewer than two values).
double standard_deviation(std::span<const double> values);

}  // namespace courier
