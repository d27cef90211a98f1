#include "tools/scenario/leg_spread.hpp"

#include <algorithm>
#include <stdexcept>

namespace courier {

std::size_t LegSpread::class_of(double d) const {
  std::size_t c = 0;
  while (c < class_bounds.size() && d > class_bounds[c]) ++c;
  return std::min(c, legs.size() - 1);
}

const LegSpread::Leg& LegSpread::draw(double d, double u) const {
  const std::vector<Leg>& sample = legs[class_of(d)];
  const auto i = static_cast<std::size_t>(u * static_cast<double>(sample.size()));
  return sample[std::min(i, sample.size() - 1)];
}

double LegSpread::travel_at(const Leg& leg, double e) const {
  if (budgets.size() == 1 || e <= budgets.front()) return leg.travel.front();
  if (e >= budgets.back()) return leg.travel.back();
  std::size_t j = 0;
  while (budgets[j + 1] < e) ++j;
  const double f = (e - budgets[j]) / (budgets[j + 1] - budgets[j]);
  return (1 - f) * leg.travel[j] + f * leg.travel[j + 1];
}

std::optional<scheduling::PathProfile> incomplete_profile(const LegSpread& spread,
                                                          const scheduling::PathProfile& pooled,
                                                          double expansion_cost, double d,
                                                          double work) {
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return std::nullopt;
  const double e0 = work / expansion_cost / d;  // expansions per cell done
  std::vector<const LegSpread::Leg*> left;
  for (const LegSpread::Leg& leg : spread.legs[spread.class_of(d)])
    if (leg.complete > e0) left.push_back(&leg);
  if (left.size() < kMinIncomplete) return std::nullopt;
  auto y_at = [&](double e) {
    double sum = 0;
    for (const LegSpread::Leg* leg : left) sum += spread.travel_at(*leg, e);
    return pooled.per_cell_travel(e * expansion_cost) * sum / static_cast<double>(left.size());
  };
  std::vector<scheduling::Breakpoint> points{{0.0, y_at(e0)}};
  for (double e : spread.budgets)
    if (e > e0) points.push_back({(e - e0) * expansion_cost, y_at(e)});
  // Lower convex hull (monotone chain), then only the falling part.
  std::vector<scheduling::Breakpoint> hull;
  for (const scheduling::Breakpoint& p : points) {
    while (hull.size() >= 2) {
      const scheduling::Breakpoint& a = hull[hull.size() - 2];
      const scheduling::Breakpoint& b = hull.back();
      if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  std::vector<scheduling::Breakpoint> falling{hull.front()};
  for (std::size_t i = 1; i < hull.size(); ++i)
    if (hull[i].y < falling.back().y * (1 - 1e-12)) falling.push_back(hull[i]);
  try {
    return scheduling::PathProfile::piecewise(std::move(falling));
  } catch (const std::invalid_argument&) {  // rounding made the hull a hair non-convex
    return std::nullopt;
  }
}

}  // namespace courier
