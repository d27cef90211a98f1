#include "scheduling/search_outlook.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace courier::scheduling {

namespace {

// The budgets (expansions per cell) for a leg of d cells, whole expansions
// apart: a budget that rounds to the previous one's expansions is dropped.
std::vector<double> whole_expansions(const std::vector<double>& budgets, double d) {
  std::vector<double> whole;
  for (double e : budgets) {
    const double expansions = std::round(e * d);
    if (whole.empty() || expansions > std::round(whole.back() * d)) whole.push_back(expansions / d);
  }
  return whole;
}

// How many of `sample` were still incomplete at each budget, up to the
// first where fewer than kMinIncomplete were: the monitoring points.
std::vector<std::size_t> incomplete_at(const std::vector<LegSpread::Leg>& sample,
                                       const std::vector<double>& budgets) {
  std::vector<std::size_t> left;
  for (double e : budgets) {
    const auto n = static_cast<std::size_t>(std::count_if(
        sample.begin(), sample.end(), [e](const LegSpread::Leg& leg) { return leg.complete > e; }));
    if (n < kMinIncomplete) break;
    left.push_back(n);
  }
  return left;
}

}  // namespace

SearchOutlook search_outlook(const LegSpread& spread, const PathProfile& pooled,
                             double expansion_cost, double d) {
  SearchOutlook o;
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return o;
  const std::vector<LegSpread::Leg>& sample = spread.legs[spread.class_of(d)];
  const double full = spread.budgets.back();
  const std::vector<double> budgets = whole_expansions(spread.budgets, d);
  const std::vector<std::size_t> left = incomplete_at(sample, budgets);
  for (std::size_t j = 0; j < left.size(); ++j) {
    // Over the legs still incomplete at e: stopping there, and those that
    // complete by the next point (from the last, all of them).
    const double e = budgets[j];
    const bool last = j + 1 == left.size();
    const double next = last ? std::numeric_limits<double>::infinity() : budgets[j + 1];
    std::size_t completing = 0;
    double stop = 0, work = 0, travel = 0, most = 0;
    const LegSpread::Budget at_e = spread.at(e), at_full = spread.at(full);
    for (const LegSpread::Leg& leg : sample) {
      if (!(leg.complete > e)) continue;
      stop += spread.travel_at(leg, at_e);
      if (leg.complete <= next) {
        ++completing;
        work += leg.complete;
        most = std::max(most, leg.complete);
        travel += spread.travel_at(leg, at_full);
      }
    }
    const auto n = static_cast<double>(left[j]);
    o.work.push_back(std::round(e * d) * expansion_cost);
    o.stop_travel.push_back(pooled.per_cell_travel(e * expansion_cost) * d * stop / n);
    o.complete_by_next.push_back(static_cast<double>(completing) / n);
    o.complete_work.push_back(
        completing ? work / static_cast<double>(completing) * d * expansion_cost : o.work.back());
    o.complete_travel.push_back(completing ? pooled.per_cell_travel(full * expansion_cost) * d *
                                                 travel / static_cast<double>(completing)
                                           : o.stop_travel.back());
    if (last) o.final_work = most * d * expansion_cost;
  }
  return o;
}

}  // namespace courier::scheduling
