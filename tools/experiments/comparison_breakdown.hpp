// A comparison broken down by scenario: when `courier compare` is given
// several scenario files (maps/*.map, say), how each scheduler did on each,
// beside the pooled summary. Printed as a table after the report and
// written as CSV (`compare --per-scenario FILE`).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/experiments/comparison.hpp"

namespace courier {

// One scheduler on one template's trials; the statistics are those of
// SchedulerSummary (tools/experiments/comparison.hpp) over those trials.
struct ScenarioBreakdown {
  std::string scenario;  // the template's name
  std::string scheduler;
  std::size_t trials = 0;
  Estimate simulated;  // mean completion, 95% CI
  double predicted = 0;
  double bias = 0, bias_fraction = 0;  // mean(predicted - simulated), and / mean simulated
  std::optional<double> coverage;      // of the 90% interval; none without a measured spread
  std::optional<double> skill;         // none when every trial simulates the same
};

// Per template (in order), per scheduler (in order).
std::vector<ScenarioBreakdown> scenario_breakdown(const ComparisonSetup& setup,
                                                  const ComparisonResult& result);

// The rows as a table, with a line saying what the columns are.
std::string scenario_breakdown_table(const std::vector<ScenarioBreakdown>& rows);

inline constexpr std::string_view kScenarioBreakdownCsvColumns =
    "scenario,scheduler,trials,simulated,simulated_half_width,predicted,bias,bias_fraction,"
    "coverage,skill";
// kScenarioBreakdownCsvColumns, then the rows (coverage and skill empty when none).
std::string scenario_breakdown_csv(const std::vector<ScenarioBreakdown>& rows);

}  // namespace courier
