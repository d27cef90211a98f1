#include "scheduling/incomplete_profile.hpp"

#include <vector>

#include "scheduling/lower_hull.hpp"

namespace courier::scheduling {

std::optional<PathProfile> incomplete_profile(const LegSpread& spread, const PathProfile& pooled,
                                              double expansion_cost, double d, double work) {
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return std::nullopt;
  const double e0 = work / expansion_cost / d;  // expansions per cell done
  std::vector<const LegSpread::Leg*> left;
  for (const LegSpread::Leg& leg : spread.legs[spread.class_of(d)])
    if (leg.complete > e0) left.push_back(&leg);
  if (left.size() < kMinIncomplete) return std::nullopt;
  auto y_at = [&](double e) {
    double sum = 0;
    const LegSpread::Budget at_e = spread.at(e);
    for (const LegSpread::Leg* leg : left) sum += spread.travel_at(*leg, at_e);
    return pooled.per_cell_travel(e * expansion_cost) * sum / static_cast<double>(left.size());
  };
  std::vector<Breakpoint> points{{0.0, y_at(e0)}};
  for (double e : spread.budgets)
    if (e > e0) points.push_back({(e - e0) * expansion_cost, y_at(e)});
  return falling_hull_profile(points, kSpreadFall);
}

}  // namespace courier::scheduling
