#include "scheduling/expected_use.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "scheduling/lower_hull.hpp"

namespace courier::scheduling {

namespace {

// `profile` with each breakpoint's x replaced by the planning legs needing
// `needs` (seconds per cell) use on average when capped there.
std::optional<PathProfile> in_expected_use(const PathProfile& profile,
                                           const std::vector<double>& needs) {
  if (needs.empty()) return std::nullopt;
  auto used = [&](double x) {
    double sum = 0;
    for (const double need : needs) sum += std::min(x, need);
    return sum / static_cast<double>(needs.size());
  };
  std::vector<Breakpoint> points;
  for (const Breakpoint& p : profile.breakpoints()) {
    const double x = used(p.x);
    if (!points.empty() && x <= points.back().x * (1 + 1e-12) + 1e-15)
      points.back().y = std::min(points.back().y, p.y);  // nothing more used: keep the best
    else
      points.push_back({x, p.y});
  }
  std::optional<PathProfile> hull = falling_hull_profile(points, kSpreadFall);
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

PathProfile expected_use_profile(const LegSpread& spread, const PathProfile& profile,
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

}  // namespace courier::scheduling
