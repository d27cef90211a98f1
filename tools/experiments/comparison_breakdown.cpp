#include "tools/experiments/comparison_breakdown.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace courier {
namespace {

// One scheduler's trials [from, to).
ScenarioBreakdown breakdown_of(const ComparisonResult& r, std::size_t k, std::size_t from,
                               std::size_t to) {
  ScenarioBreakdown b;
  b.trials = to - from;
  const std::vector<double> simulated(r.simulated[k].begin() + static_cast<std::ptrdiff_t>(from),
                                      r.simulated[k].begin() + static_cast<std::ptrdiff_t>(to));
  b.simulated = mean_of(simulated);
  const double n = static_cast<double>(b.trials);
  double predicted = 0, relative = 0, relative_to_mean = 0, covered = 0;
  bool measured = true;
  for (std::size_t t = from; t < to; ++t) {
    const double p = r.predicted[k][t], s = r.simulated[k][t];
    predicted += p;
    relative += s > 0 ? std::abs(p - s) / s : 0;
    relative_to_mean += s > 0 ? std::abs(b.simulated.value - s) / s : 0;
    measured = measured && r.high[k][t] > r.low[k][t];
    covered += r.low[k][t] <= s && s <= r.high[k][t] ? 1 : 0;
  }
  b.predicted = n > 0 ? predicted / n : 0;
  b.bias = b.predicted - b.simulated.value;
  b.bias_fraction = b.simulated.value > 0 ? b.bias / b.simulated.value : 0;
  if (measured && n > 0) b.coverage = covered / n;
  if (relative_to_mean > 0) b.skill = relative / relative_to_mean;
  return b;
}

std::string csv_field(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '"' || c == '\n') c = '_';
  return text;
}

}  // namespace

std::vector<ScenarioBreakdown> scenario_breakdown(const ComparisonSetup& setup,
                                                  const ComparisonResult& result) {
  std::vector<ScenarioBreakdown> rows;
  const auto per = static_cast<std::size_t>(setup.trials);
  for (std::size_t t = 0; t < setup.templates.size(); ++t) {
    const Scenario& s = setup.templates[t];
    for (std::size_t k = 0; k < setup.schedulers.size(); ++k) {
      ScenarioBreakdown b = breakdown_of(result, k, t * per, (t + 1) * per);
      b.scenario = s.name.empty() ? s.file : s.name;
      b.scheduler = setup.schedulers[k].label();
      rows.push_back(std::move(b));
    }
  }
  return rows;
}

std::string scenario_breakdown_table(const std::vector<ScenarioBreakdown>& rows) {
  std::size_t width = 12;
  for (const ScenarioBreakdown& b : rows) width = std::max(width, b.scenario.size());
  std::string out = fmt::format("{:<{}} {:<14} {:>6} {:>19} {:>11} {:>9} {:>8} {:>9} {:>7}\n",
                                "per scenario", width, "scheduler", "trials", "simulated s (95%)",
                                "predicted s", "bias s", "bias %", "coverage", "skill");
  for (const ScenarioBreakdown& b : rows)
    out += fmt::format(
        "{:<{}} {:<14} {:>6} {:>10.1f} +- {:<5.1f} {:>11.1f} {:>+9.1f} {:>+7.1f}% {:>9} {:>7}\n",
        b.scenario, width, b.scheduler, b.trials, b.simulated.value, b.simulated.half_width,
        b.predicted, b.bias, 100 * b.bias_fraction,
        b.coverage ? fmt::format("{:.1f}%", 100 * *b.coverage) : std::string("-"),
        b.skill ? fmt::format("{:.3f}", *b.skill) : std::string("-"));
  return out +
         "per scenario: each template's trials alone; bias = mean(predicted - simulated); "
         "coverage of the 90% interval and skill as above\n";
}

std::string scenario_breakdown_csv(const std::vector<ScenarioBreakdown>& rows) {
  std::string csv = std::string(kScenarioBreakdownCsvColumns) + '\n';
  auto optional = [](const std::optional<double>& v) {
    return v ? fmt::format("{}", *v) : std::string();
  };
  for (const ScenarioBreakdown& b : rows)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_field(b.scenario), b.scheduler,
                       b.trials, b.simulated.value, b.simulated.half_width, b.predicted, b.bias,
                       b.bias_fraction, optional(b.coverage), optional(b.skill));
  return csv;
}

}  // namespace courier
