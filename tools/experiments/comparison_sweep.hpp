// A sweep of a comparison over one scenario key: `courier compare --sweep
// KEY=A:B:STEP` runs, for each value, the comparison with `--set KEY=VALUE`
// (the same trials, seeds and schedulers at every point, so the points are
// paired as the schedulers are), then tabulates and plots the points.
#pragma once

#include <string>
#include <vector>

#include "tools/experiments/comparison.hpp"

namespace courier {

struct ComparisonSweep {
  std::string key;                  // a dotted scenario key, as --set takes it
  std::vector<std::string> values;  // as --set is given them
  std::string setting(std::size_t point) const { return key + "=" + values[point]; }
};

inline constexpr std::size_t kMaxSweepPoints = 1000;

// "KEY=A:B:STEP": A, A + STEP, ... while <= B (to rounding), written with as
// many decimals as A, B and STEP have; or "KEY=V1,V2,...": those values.
// Throws std::invalid_argument for no '=', an empty key or value, a range
// whose ends are not numbers, a STEP <= 0, B < A, or more than
// kMaxSweepPoints points.
ComparisonSweep parse_sweep(const std::string& text);

// The point's setting as a file name: characters other than letters,
// digits and ._=- written as '_' (deliveries=8).
std::string sweep_point_tag(const ComparisonSweep& sweep, std::size_t point);

// `file` with the point's tag before its extension (out.csv ->
// out.deliveries=8.csv).
std::string sweep_point_file(const std::string& file, const ComparisonSweep& sweep,
                             std::size_t point);

// Per point and scheduler: the simulated mean completion with its 95%
// interval, the predicted mean, the bias (with its interval, and in % of the
// simulated mean), the 90% interval's coverage and the skill; then per point and pair, the mean
// difference with its interval. `points[i]` is the comparison at sweep.values[i].
std::string sweep_table(const ComparisonSweep& sweep, const std::vector<ComparisonResult>& points);

// The gnuplot script (for write_svg_plot) of two panels over the swept
// value, a line per scheduler: the simulated mean completion with its 95%
// interval and the predicted mean dashed beside it; below, the bias in % of
// the simulated mean with its 95% interval. Values that are not all numbers
// are placed evenly and labelled.
std::string sweep_plot_script(const ComparisonSweep& sweep,
                              const std::vector<ComparisonResult>& points);

}  // namespace courier
