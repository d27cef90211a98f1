// The figures of a comparison (`courier compare --plots DIR`), SVG drawn by
// gnuplot (tools/experiments/plot.hpp), each with its script beside it:
//
//   predicted-vs-simulated.svg  every trial's predicted against simulated
//                               completion, with its 90% prediction interval
//                               as a bar (where the profile measured one)
//   completion-boxplot.svg      the simulated completions per scheduler
//   completion-cdf.svg          their empirical distribution per scheduler
//   schedule.svg                one trial's deliberation schedule, planned
//                               and simulated (the paper's Figure 4)
//
// Schedulers whose trials coincide (plan-first and greedy; pr2 and pr3 on
// worlds where Pr-III plans no prefix) are drawn as one series named
// "plan-first = greedy", so that none hides another (comparison_series);
// the others each get their own colour and marker.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tools/experiments/comparison.hpp"

namespace courier {

// A series: the schedulers (indices into the setup's) whose simulated
// completions coincide on every trial (to 1e-9, relative) and, with
// `predicted_too`, whose predictions do to 0.1% (less than a pixel: pr2
// and pr3 differ by 1e-7 where Pr-III plans no prefix), in the order given;
// named by their labels joined with " = ". The scatter draws predicted
// against simulated, so it asks for both; the box plots and CDFs draw
// simulated completions only.
struct ComparisonSeries {
  std::vector<std::size_t> schedulers;
  std::string name;
};
std::vector<ComparisonSeries> comparison_series(const ComparisonSetup& setup,
                                                const ComparisonResult& result, bool predicted_too);

struct ComparisonPlots {
  std::string folder;
  std::size_t schedule_trial = 0;  // the trial schedule.svg shows
  // The scheduler it shows (an index into the setup's); by default pr1 if
  // given (with the calibrated profile), else the first.
  std::optional<std::size_t> schedule_scheduler;
};

// Writes the figures above into `plots.folder` (created); returns their paths.
// Precondition: plots.schedule_trial < trial_count(setup). Throws InputError
// when gnuplot is missing or fails.
std::vector<std::string> write_comparison_plots(const ComparisonSetup& setup,
                                                const ComparisonResult& result,
                                                const ComparisonPlots& plots);

}  // namespace courier
