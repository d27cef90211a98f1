#include "scheduling/pr3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"

namespace courier::scheduling {
namespace {

// The suffix l_i..l_k as Pr-II sees it, and psi(q): the rest of the tour's
// expected time after the robot reaches l_i, given q seconds of improvement
// already done while it drove: wait until t* if q < t*, then Pr-I of the
// expected equal legs, alpha g(max(q, t*)).
struct Suffix {
  double alpha;      // PrI(k - i unit legs) / (k - i)
  double d_s;        // given length of the suffix
  double d_star;     // D*
  double rho;        // lambda(n) / t0
  double best_time;  // t*, the Pr-II optimum without head start
  double length(double t) const { return d_star + std::exp(-rho * t) * (d_s - d_star); }
  double psi(double q) const {
    return std::max(0.0, best_time - q) + alpha * length(std::max(q, best_time));
  }
};

// Paper's profile: the prefix schedule and improvement time that minimise
// E_i + psi(E_i - Delta_i). For a total prefix deliberation D, latest-first
// minimises E_i (Sched-1's argument) and psi is non-increasing with slope
// >= -1, so latest-first is optimal for each D; on leg j's range of D,
// E_i = max of three lines in t (as in Sched-1) and q = E_i - C_{>j} - t.
// The objective is convex in t (a convex program's partial minimum), so its
// minimum is at an end, a crossing of two lines, the kink q = t*, or where
// d/dt = b + (b - 1) psi'(q) = 0 on a line a + b t.
struct Split {
  double value = std::numeric_limits<double>::infinity();
  std::size_t leg = 0;  // leg j holding t; later prefix legs fully planned
  double t = 0;
  double q = 0;
};

Split split_two_point(const PathProfile& profile, std::span<const double> legs, const Suffix& s) {
  const std::size_t k = legs.size();
  const double c = profile.slope(0);
  std::vector<double> unplanned(k + 1, 0.0), caps_after(k + 1, 0.0);
  for (std::size_t i = k; i-- > 0;) {
    unplanned[i] = unplanned[i + 1] + profile.unplanned_travel(legs[i]);
    caps_after[i] =
        i + 1 < k ? caps_after[i + 1] + profile.max_useful_deliberation(legs[i + 1]) : 0;
  }
  const double gain = s.alpha * s.rho * (s.d_s - s.d_star);  // -psi'(q) = gain e^{-rho q}, q > t*
  Split best;
  double suffix_max = -std::numeric_limits<double>::infinity();
  for (std::size_t j = k; j-- > 0;) {
    const double cap = profile.max_useful_deliberation(legs[j]);
    const double before = caps_after[j];
    std::array<std::array<double, 2>, 3> lines{};
    std::size_t count = 0;
    if (j > 0) lines[count++] = {unplanned[0] - c * before, -c};
    lines[count++] = {unplanned[j] - c * before, 1 - c};
    if (j + 1 < k) lines[count++] = {before + suffix_max, 1.0};
    auto arrival = [&](double t) {
      double v = lines[0][0] + lines[0][1] * t;
      for (std::size_t n = 1; n < count; ++n) v = std::max(v, lines[n][0] + lines[n][1] * t);
      return v;
    };
    std::vector<double> candidates{0.0, cap};
    for (std::size_t p = 0; p < count; ++p) {
      const auto [a, b] = lines[p];
      for (std::size_t r = p + 1; r < count; ++r)
        if (b != lines[r][1]) candidates.push_back((lines[r][0] - a) / (b - lines[r][1]));
      if (b == 1) continue;
      candidates.push_back((s.best_time - a + before) / (b - 1));  // q = t*
      if (b < 0 && gain > 0) {
        const double q = std::log(gain * (b - 1) / b) / s.rho;  // b + (b - 1) psi'(q) = 0
        if (q > s.best_time) candidates.push_back((q - a + before) / (b - 1));
      }
    }
    for (double t : candidates) {
      if (!(t >= 0 && t <= cap)) continue;
      const double e = arrival(t);
      const double q = std::max(0.0, e - before - t);
      const double value = e + s.psi(q);
      const bool better = value < best.value - 1e-13 * std::abs(value);
      const bool tie_less = value <= best.value + 1e-13 * std::abs(value) && best.leg == j &&
                            t < best.t;  // ties: the least D
      if (better || tie_less) best = {std::min(value, best.value), j, t, q};
    }
    suffix_max = std::max(suffix_max, unplanned[j] - caps_after[j] - c * (caps_after[j] + cap));
  }
  return best;
}

std::vector<double> latest_first(const PathProfile& profile, std::span<const double> legs,
                                 const Split& split) {
  std::vector<double> delta(legs.size(), 0.0);
  delta[split.leg] = split.t;
  for (std::size_t i = split.leg + 1; i < legs.size(); ++i)
    delta[i] = profile.max_useful_deliberation(legs[i]);
  return delta;
}

}  // namespace

Schedule pr3(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour) {
  detail::validate_legs(legs);
  const std::size_t k = legs.size();
  const bool two_point = profile.segments() == 1;
  std::vector<double> suffix_length(k + 1, 0.0);
  for (std::size_t i = k; i-- > 0;) suffix_length[i] = suffix_length[i + 1] + legs[i];

  // i = k: Pr-I of the whole tour.
  double best = detail::sched1_outcome(profile, legs).completion;
  std::size_t best_prefix = k;
  Split best_split;
  Suffix best_suffix{};
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t rest = k - i;
    const std::size_t n = rest + 1;
    // i = 0 is Pr-II: an uncalibrated lambda(k + 1) is an error (lambda_for
    // throws below). A later suffix size never calibrated is not an option.
    if (i > 0 && !tour.calibrated_for(n)) continue;
    if (!(suffix_length[i] > tour.optimal_length())) continue;  // nothing to improve
    const std::vector<double> unit(rest, 1.0);
    Suffix s{};
    s.alpha = detail::sched1_outcome(profile, unit).completion / static_cast<double>(rest);
    s.d_s = suffix_length[i];
    s.d_star = tour.optimal_length();
    s.rho = tour.lambda_for(n) / tour.exchange_time();
    s.best_time = best_improvement_time(tour, s.alpha, s.d_s, n);
    Split split;
    if (i == 0) {
      split = {s.psi(0), 0, 0, 0};
    } else if (two_point) {
      split = split_two_point(profile, legs.first(i), s);
    } else {  // convex profile: the prefix gets its own Sched-1 schedule
      const detail::Sched1Outcome prefix = detail::sched1_outcome(profile, legs.first(i));
      const double q = prefix.completion - prefix.deliberation;
      split = {prefix.completion + s.psi(q), 0, 0, q};
    }
    // No improvement at all would be the unimproved suffix priced as equal legs: not a plan.
    if (std::max(split.q, s.best_time) > 0 && split.value < best)
      best = split.value, best_prefix = i, best_split = split, best_suffix = s;
  }

  if (best_prefix == k) {
    Schedule all = sched1(profile, legs);
    all.scheduler = "pr3";
    all.prefix = k;
    return all;
  }
  const std::span<const double> prefix = legs.first(best_prefix);
  const std::vector<double> delta = best_prefix == 0 ? std::vector<double>{}
                                    : two_point      ? latest_first(profile, prefix, best_split)
                                                     : detail::sched1_deliberation(profile, prefix);
  detail::TimelineBuilder builder(profile, "pr3", k);
  for (std::size_t i = 0; i < best_prefix; ++i) builder.add_leg(legs[i], delta[i]);
  const double q = builder.robot_time() - builder.processor_time();
  const double tau = std::max(q, best_suffix.best_time);
  builder.add_tour_improvement(tau);
  const std::size_t rest = k - best_prefix;
  const double leg_length = best_suffix.length(tau) / static_cast<double>(rest);
  const Schedule per_unit = sched1(profile, std::vector<double>(rest, 1.0));
  for (const LegPlan& leg : per_unit.legs)
    builder.add_leg(leg_length, leg.deliberation * leg_length, true);
  return builder.finish(best_prefix);
}

}  // namespace courier::scheduling
