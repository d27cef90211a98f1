#include "scheduling/incomplete_profile.hpp"

#include <algorithm>
#include <vector>

#include "scheduling/lower_hull.hpp"

namespace courier::scheduling {

std::size_t incomplete_count(const LegSpread& spread, std::size_t c, double e0) {
  const std::vector<LegSpread::Leg>& sample = spread.legs[c];
  return static_cast<std::size_t>(std::count_if(
      sample.begin(), sample.end(), [e0](const LegSpread::Leg& leg) { return leg.complete > e0; }));
}

IncompleteLegs incomplete_legs(const LegSpread& spread, std::size_t c, double e0) {
  IncompleteLegs left;
  for (const LegSpread::Leg& leg : spread.legs[c])
    if (leg.complete > e0) left.legs.push_back(&leg);
  if (left.legs.size() < kMinIncomplete) return left;
  for (const double e : spread.budgets) {
    double sum = 0;
    const LegSpread::Budget at_e = spread.at(e);
    for (const LegSpread::Leg* leg : left.legs) sum += spread.travel_at(*leg, at_e);
    left.travel_sum.push_back(sum);
  }
  return left;
}

std::optional<PathProfile> incomplete_profile(const LegSpread& spread, const PathProfile& pooled,
                                              double expansion_cost, double d, double work,
                                              const IncompleteLegs& left) {
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return std::nullopt;
  const double e0 = work / expansion_cost / d;  // expansions per cell done
  if (left.legs.size() < kMinIncomplete) return std::nullopt;
  const auto n = static_cast<double>(left.legs.size());
  auto mean = [&](double e, double sum) {
    return pooled.per_cell_travel(e * expansion_cost) * sum / n;
  };
  double sum0 = 0;
  const LegSpread::Budget at_e0 = spread.at(e0);
  for (const LegSpread::Leg* leg : left.legs) sum0 += spread.travel_at(*leg, at_e0);
  std::vector<Breakpoint> points{{0.0, mean(e0, sum0)}};
  for (std::size_t b = 0; b < spread.budgets.size(); ++b) {
    const double e = spread.budgets[b];
    if (e > e0) points.push_back({(e - e0) * expansion_cost, mean(e, left.travel_sum[b])});
  }
  return falling_hull_profile(points, kSpreadFall);
}

std::optional<PathProfile> incomplete_profile(const LegSpread& spread, const PathProfile& pooled,
                                              double expansion_cost, double d, double work) {
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return std::nullopt;
  const double e0 = work / expansion_cost / d;
  return incomplete_profile(spread, pooled, expansion_cost, d, work,
                            incomplete_legs(spread, spread.class_of(d), e0));
}

}  // namespace courier::scheduling
