#include "tools/scenario/leg_spread.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace courier {

std::size_t LegSpread::class_of(double d) const {
  std::size_t c = 0;
  while (c < class_bounds.size() && d > class_bounds[c]) ++c;
  return std::min(c, legs.size() - 1);
}

bool LegSpread::has_distances() const {
  if (legs.empty()) return false;
  for (const std::vector<Leg>& sample : legs)
    for (const Leg& leg : sample)
      if (!(leg.distance > 0)) return false;
  return true;
}

const LegSpread::Leg& LegSpread::draw_any(double u) const {
  const double at = u * static_cast<double>(legs.size());
  const std::size_t c = std::min(static_cast<std::size_t>(at), legs.size() - 1);
  return draw_in(c, at - static_cast<double>(c));
}

LegSpread::Budget LegSpread::at(double e) const {
  if (budgets.size() == 1 || e <= budgets.front()) return {};
  if (e >= budgets.back()) return {0, 0, Budget::last};
  // The first j with e <= budgets[j + 1].
  const auto j = static_cast<std::size_t>(std::lower_bound(budgets.begin() + 1, budgets.end(), e) -
                                          (budgets.begin() + 1));
  return {j, (e - budgets[j]) / (budgets[j + 1] - budgets[j]), Budget::between};
}

double LegSpread::travel_at(const Leg& leg, const Budget& b) const {
  switch (b.where) {
    case Budget::first:
      return leg.travel.front();
    case Budget::last:
      return leg.travel.back();
    case Budget::between:
      break;
  }
  return (1 - b.f) * leg.travel[b.j] + b.f * leg.travel[b.j + 1];
}

double LegSpread::travel_at(const Leg& leg, double e) const { return travel_at(leg, at(e)); }

namespace {

// The lower convex hull of points with increasing x (monotone chain), only
// its falling part; nothing when rounding leaves it a hair non-convex.
std::optional<scheduling::PathProfile> falling_hull(
    const std::vector<scheduling::Breakpoint>& points) {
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
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

}  // namespace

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
  return falling_hull(points);
}

namespace {

// `profile` with each breakpoint's x replaced by the planning legs needing
// `needs` (seconds per cell) use on average when capped there.
std::optional<scheduling::PathProfile> in_expected_use(const scheduling::PathProfile& profile,
                                                       const std::vector<double>& needs) {
  if (needs.empty()) return std::nullopt;
  auto used = [&](double x) {
    double sum = 0;
    for (const double need : needs) sum += std::min(x, need);
    return sum / static_cast<double>(needs.size());
  };
  std::vector<scheduling::Breakpoint> points;
  for (const scheduling::Breakpoint& p : profile.breakpoints()) {
    const double x = used(p.x);
    if (!points.empty() && x <= points.back().x * (1 + 1e-12) + 1e-15)
      points.back().y = std::min(points.back().y, p.y);  // nothing more used: keep the best
    else
      points.push_back({x, p.y});
  }
  std::optional<scheduling::PathProfile> hull = falling_hull(points);
  if (!hull) return std::nullopt;
  const double all = used(std::numeric_limits<double>::infinity());
  return hull->with_complete_at(std::max(all, hull->breakpoints().back().x));
}

}  // namespace

std::vector<double> complete_costs(const LegSpread& spread, double expansion_cost, double d) {
  std::vector<double> needs;
  if (spread.empty()) return needs;
  for (const LegSpread::Leg& leg : spread.legs[spread.class_of(d)])
    needs.push_back(leg.complete * expansion_cost);
  return needs;
}

scheduling::PathProfile expected_use_profile(const LegSpread& spread,
                                             const scheduling::PathProfile& profile,
                                             double expansion_cost, double d) {
  if (spread.empty() || !(expansion_cost > 0)) return profile;
  return in_expected_use(profile, complete_costs(spread, expansion_cost, d)).value_or(profile);
}

double allotment_for_use(const LegSpread& spread, double expansion_cost, double d, double use) {
  if (spread.empty() || !(expansion_cost > 0)) return use;
  std::vector<double> needs = complete_costs(spread, expansion_cost, d);
  std::sort(needs.begin(), needs.end());
  return allotment_for_use(needs, d, use);
}

double allotment_for_use(std::span<const double> sorted_needs, double d, double use) {
  if (sorted_needs.empty() || !(d > 0) || !(use > 0)) return use;
  // used(x) = (sum of the needs below x + x * how many are not) / n: find x.
  const double n = static_cast<double>(sorted_needs.size()), u = use / d;
  double below = 0;
  for (std::size_t k = 0; k < sorted_needs.size(); ++k) {
    const double x = (u * n - below) / (n - static_cast<double>(k));
    if (x <= sorted_needs[k]) return x * d;
    below += sorted_needs[k];
  }
  return sorted_needs.back() * d;  // every measured leg completes: plan until complete
}

SearchOutlook search_outlook(const LegSpread& spread, const scheduling::PathProfile& pooled,
                             double expansion_cost, double d) {
  SearchOutlook o;
  if (spread.empty() || !(d > 0) || !(expansion_cost > 0)) return o;
  const std::vector<LegSpread::Leg>& sample = spread.legs[spread.class_of(d)];
  const double full = spread.budgets.back();
  std::vector<double> budgets;  // expansions per cell, whole expansions apart
  for (double e : spread.budgets) {
    const double expansions = std::round(e * d);
    if (budgets.empty() || expansions > std::round(budgets.back() * d))
      budgets.push_back(expansions / d);
  }
  // The points where at least kMinIncomplete measured legs were still
  // incomplete; from the last of them, a search runs to completion.
  auto incomplete_at = [&sample](double e) {
    return static_cast<std::size_t>(std::count_if(
        sample.begin(), sample.end(), [e](const LegSpread::Leg& leg) { return leg.complete > e; }));
  };
  std::size_t points = 0;
  while (points < budgets.size() && incomplete_at(budgets[points]) >= kMinIncomplete) ++points;
  for (std::size_t j = 0; j < points; ++j) {
    const double e = budgets[j];
    const bool last = j + 1 == points;
    const double next = last ? std::numeric_limits<double>::infinity() : budgets[j + 1];
    std::size_t left = 0, completing = 0;
    double stop = 0, work = 0, travel = 0, most = 0;
    for (const LegSpread::Leg& leg : sample) {
      if (!(leg.complete > e)) continue;
      ++left;
      stop += spread.travel_at(leg, e);
      if (leg.complete <= next) {
        ++completing;
        work += leg.complete;
        most = std::max(most, leg.complete);
        travel += spread.travel_at(leg, full);
      }
    }
    o.work.push_back(std::round(e * d) * expansion_cost);
    o.stop_travel.push_back(pooled.per_cell_travel(e * expansion_cost) * d * stop /
                            static_cast<double>(left));
    o.complete_by_next.push_back(static_cast<double>(completing) / static_cast<double>(left));
    o.complete_work.push_back(
        completing ? work / static_cast<double>(completing) * d * expansion_cost : o.work.back());
    o.complete_travel.push_back(completing ? pooled.per_cell_travel(full * expansion_cost) * d *
                                                 travel / static_cast<double>(completing)
                                           : o.stop_travel.back());
    if (last) o.final_work = most * d * expansion_cost;
  }
  return o;
}

}  // namespace courier
