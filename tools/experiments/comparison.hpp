// A comparison of schedulers: trials of scenarios, each simulated under every
// scheduler, predicted against simulated completion. What `courier compare`
// computes; a trial is a unit of a batch (tools/experiments/batch.hpp), so comparisons
// run on every core, shard and resume like calibrations.
//
// Trial u of a comparison with T trials per template is template u / T with
// the seed seed0 + u % T (seed0: --seed, else the template's own), so every
// scheduler sees the same worlds and the differences are paired. A scheduler
// is named as in scenarios (scheduling/scheduler.hpp's table), or with
// ":paper" to plan with the paper's one-slope fit to the calibrated default
// profile instead of the scenario's (convex) one.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scheduling/scheduler.hpp"
#include "tools/experiments/estimate.hpp"
#include "tools/experiments/trial_record.hpp"
#include "tools/runs/resolved_scenario.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct SchedulerSpec {
  std::string scheduler;  // a name in the scheduler table
  bool paper_profile = false;
  const scheduling::SchedulerTraits* row = nullptr;  // its row, found once by parse_scheduler_spec
  std::string label() const { return paper_profile ? scheduler + ":paper" : scheduler; }
  // Its row of the table. Precondition: made by parse_scheduler_spec.
  const scheduling::SchedulerTraits& traits() const { return *row; }
};

// Throws std::invalid_argument for an unknown name.
SchedulerSpec parse_scheduler_spec(const std::string& text);

// Two schedulers of a comparison, by their index in ComparisonSetup::schedulers.
using SchedulerPair = std::array<std::size_t, 2>;

struct ComparisonSetup {
  std::vector<Scenario> templates;  // the scenario files, or the standard scenario
  int trials = 200;                 // per template
  std::optional<std::uint64_t> seed;
  std::vector<SchedulerSpec> schedulers;
  std::optional<double> expansion_cost;  // overrides the templates'
  // The pairs to compare (a against b); none: default_pairs.
  std::optional<std::vector<SchedulerPair>> pairs;
  // Per template, where its profile comes from, for the CSV: "built-in",
  // "auto:HASH" (the auto calibration's cache entry, FileCache::hash of its key), "inline" or the
  // profile file's path (empty: not recorded).
  std::vector<std::string> profile_sources;
};

// `--pairs`: "a:b,c:d" (labels of `schedulers`, as --schedulers spells them)
// or "all" (every unordered pair, each later one against each earlier one).
// Throws std::invalid_argument for a malformed list, a label not in
// `schedulers`, or a scheduler paired with itself.
std::vector<SchedulerPair> parse_scheduler_pairs(const std::string& text,
                                                 const std::vector<SchedulerSpec>& schedulers);

// The standard scenario of docs/model.md: 64 x 64, p = 0.2, 12 deliveries in a
// random order, the calibrated default profile and planning costs.
Scenario standard_scenario();

std::size_t trial_count(const ComparisonSetup& setup);
std::uint64_t trial_seed(const ComparisonSetup& setup, std::size_t trial);
// The scenario of `trial` as `spec` runs it.
Scenario trial_scenario(const ComparisonSetup& setup, std::size_t trial, const SchedulerSpec& spec);
// That scenario resolved (tools/runs/resolved_scenario.hpp) on the trial's
// world: `world` is built on the first call of a trial (it depends on the
// scenario and the trial's seed, never on the scheduler) and reused after.
ResolvedScenario resolve_trial(const ComparisonSetup& setup, std::size_t trial,
                               const SchedulerSpec& spec, std::optional<World>& world);
// Record, for each scheduler in order: predicted and simulated completion,
// the interval's ends, the scheduled and the used path-planning seconds, the
// predicted and simulated time from the halfway arrival to the end, the
// legs' predicted and simulated travel per class of d, and the trial's
// TrialMetrics.
std::string run_trial(const ComparisonSetup& setup, std::size_t trial);

// The error of the legs' predicted travel in one class of d, pooled over
// trials: sum(predicted - simulated) / sum(simulated) and sum|...| / sum(simulated).
struct LegClassError {
  double from = 0, to = 0;  // from < d <= to (to = 0: no upper bound)
  std::size_t legs = 0;
  double bias = 0, absolute = 0;
};

struct SchedulerSummary {
  std::string label;
  Estimate simulated;       // mean completion, CI over trials
  double simulated_sd = 0;  // spread
  Estimate predicted;
  Estimate bias;             // mean(predicted - simulated)
  double bias_fraction = 0;  // bias / mean simulated
  double mean_absolute_error = 0;
  double mae_fraction = 0;        // / mean simulated
  double trial_mae_fraction = 0;  // mean over trials of |predicted - simulated| / simulated
  double r_squared = 0;           // 1 - sum (predicted - simulated)^2 / sum (simulated - mean)^2
  // trial_mae_fraction over that of always predicting the mean simulated
  // completion m: mean |p - s| / s over mean |m - s| / s. 1 is worthless,
  // lower is better; none when every trial simulates the same completion.
  std::optional<double> skill;
  // Share of trials whose simulated completion lies in the 90% prediction
  // interval; none when the profile has no measured spread.
  std::optional<double> coverage;
  // Of the path planning the up-front schedule set aside, the share no
  // planning used (1 - used / scheduled, over all trials; A* that completes
  // early leaves its allotment's rest).
  std::optional<double> unused_fraction;
  // The predicted time from the halfway arrival (the end of leg ceil(k/2))
  // to the end against the simulated one: mean |error| / simulated and mean
  // signed error / simulated. Closed loop predicts it afresh there; open loop
  // keeps its plan's.
  double halfway_error = 0, halfway_bias = 0;
  // Per class of leg length; empty when the profile has no measured spread.
  std::vector<LegClassError> leg_classes;
};

// a against b over the same trials.
struct PairedComparison {
  std::string a, b;
  Estimate difference;             // mean(simulated_a - simulated_b): negative is better for a
  double difference_fraction = 0;  // / mean simulated of b
  double win_rate = 0;             // trials a < b (ties count half)
  bool identical = false;  // the same simulated completion on every trial (to 1e-9, relative)
  // Whether each improves the tour order (needs_tour_profile) or keeps the
  // order given: when they differ, the difference includes tour ordering.
  bool a_improves_tour = false, b_improves_tour = false;
  bool tour_order_differs() const { return a_improves_tour != b_improves_tour; }
  bool no_worse() const { return difference.value - difference.half_width <= 0; }
};

struct ComparisonResult {
  std::vector<std::vector<double>> predicted, simulated;  // [scheduler][trial]
  std::vector<std::vector<double>> low, high;             // the 90% interval (low == high: none)
  std::vector<std::vector<TrialRecord>> records;          // [scheduler][trial], all of it
  std::vector<SchedulerSummary> summaries;
  std::vector<PairedComparison> pairs;
};

// The pairs compared when --pairs is not given: every scheduler against
// each baseline present (none, plan-first, greedy), tour improvers against
// pr1 and against the tour improvers before them, X:paper against X, closed
// loop against open loop and monitored against unmonitored; then every
// scheduler not yet paired with the first one given against it.
std::vector<SchedulerPair> default_pairs(const std::vector<SchedulerSpec>& schedulers);

// Parses the records (index order) and computes the statistics, for the
// setup's pairs (default_pairs without them).
ComparisonResult summarise(const ComparisonSetup& setup, const std::vector<std::string>& records);

// The CSV's columns (its header line, without the newline): the trial,
// then the trial record's fields marked for the CSV (trial_record.hpp),
// then the profile; comparison_csv writes them from the table, and a test
// holds them to this line. New columns are appended, so readers by
// position keep working.
inline constexpr std::string_view kComparisonCsvColumns =
    "trial,scenario,seed,scheduler,predicted,simulated,predicted_low,predicted_high,"
    "planning_used,expansions,fallback_cells,tour_given,tour_driven,profile";

// The CSV's header line as the table makes it (kComparisonCsvColumns).
std::string comparison_csv_columns();

// The header, then one row per trial and scheduler (without a measured
// spread, low = high = predicted).
std::string comparison_csv(const ComparisonSetup& setup, const ComparisonResult& result);

}  // namespace courier
