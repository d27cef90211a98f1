#include "scheduling/sched2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/sched1.hpp"

namespace courier::scheduling {

double pr1_per_length(const PathProfile& profile, std::size_t k) {
  const std::vector<double> unit(k, 1.0);
  return sched1(profile, unit).predicted_completion / static_cast<double>(k);
}

double best_improvement_time(const TourProfile& tour, double alpha, double d_s, std::size_t n,
                             double at_least) {
  const double excess = d_s - tour.optimal_length();
  if (!(excess > 0)) return at_least;
  const double rate = tour.lambda_for(n) / tour.exchange_time();
  // h'(t) = 1 - alpha rate excess e^{-rate t}: zero at ln(alpha rate excess) / rate.
  const double t = std::log(alpha * rate * excess) / rate;
  return std::max(at_least, t > 0 ? t : 0.0);
}

Schedule sched2(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour) {
  detail::validate_legs(legs);
  const std::size_t k = legs.size();
  const std::size_t n = k + 1;
  double d_s = 0;
  for (double d : legs) d_s += d;
  Schedule given = sched1(profile, legs);
  given.scheduler = SchedulerId::pr2;
  const std::vector<double> unit(k, 1.0);
  const Schedule per_unit = sched1(profile, unit);
  const double alpha = per_unit.predicted_completion / static_cast<double>(k);
  const double t = best_improvement_time(tour, alpha, d_s, n);
  const double improved_length = tour.expected_length(d_s, n, t);
  if (!(t > 0) || given.predicted_completion <= t + alpha * improved_length) return given;
  // Pr-I of the expected improved tour: the unit-leg schedule scaled by L.
  const double leg_length = improved_length / static_cast<double>(k);
  detail::TimelineBuilder builder(profile, SchedulerId::pr2);
  builder.add_tour_improvement(t);
  for (const LegPlan& leg : per_unit.legs)
    builder.add_leg(leg_length, leg.deliberation * leg_length, true);
  return builder.finish();
}

namespace {

// The improvement times t >= 0 whose expected leg g(t)/k lies in class c of
// `p` ([from, to], to possibly infinite), or nothing. g falls from d_s
// towards D*: g(t) <= B from t = ln((d_s - D*) / (B - D*)) / rate on.
struct Times {
  double from = 0, to = 0;
};
std::optional<Times> times_in_class(const LengthProfiles& p, std::size_t c, const TourProfile& tour,
                                    double d_s, std::size_t n, std::size_t k) {
  const double d_star = tour.optimal_length(), excess = d_s - d_star;
  const double rate = tour.lambda_for(n) / tour.exchange_time();
  const double legs = static_cast<double>(k);
  auto reached = [&](double bound) {  // the first t with g(t) <= bound; inf: never
    if (bound >= d_s) return 0.0;
    if (bound <= d_star) return std::numeric_limits<double>::infinity();
    return std::log(excess / (bound - d_star)) / rate;
  };
  Times t;
  t.from = p.bounded_above(c) ? reached(p.bounds[c] * legs) : 0.0;
  t.to = c == 0 ? std::numeric_limits<double>::infinity() : reached(p.lower(c) * legs);
  if (!std::isfinite(t.from) || t.from > t.to) return std::nullopt;
  return t;
}

}  // namespace

Schedule sched2(const LengthProfiles& profiles, std::span<const double> legs,
                const TourProfile& tour) {
  detail::validate_legs(legs);
  const std::size_t k = legs.size();
  const std::size_t n = k + 1;
  double d_s = 0;
  for (double d : legs) d_s += d;
  Schedule given;
  if (profiles.classes() == 1) {
    given = sched1(profiles.profiles.front(), legs);
  } else {
    std::vector<PathProfile> own;
    for (const double d : legs) own.push_back(profiles.of(d));
    given = sched1(own, legs);
  }
  given.scheduler = SchedulerId::pr2;
  if (!(d_s - tour.optimal_length() > 0)) return given;
  // Per class: Pr-I of k unit legs, and alpha = its completion / k.
  std::vector<Schedule> per_unit;
  const std::vector<double> unit(k, 1.0);
  for (const PathProfile& p : profiles.profiles) per_unit.push_back(sched1(p, unit));
  auto alpha = [&](std::size_t c) {
    return per_unit[c].predicted_completion / static_cast<double>(k);
  };
  // Each class's optimum held in its times, valued by the class its
  // expected leg really falls in (rounding at a bound). As in sched2: the
  // given tour where the least of h is at t = 0, or no better than it.
  double best_t = 0, best_value = std::numeric_limits<double>::infinity();
  std::size_t best_class = 0;
  for (std::size_t c = 0; c < profiles.classes(); ++c) {
    const std::optional<Times> times = times_in_class(profiles, c, tour, d_s, n, k);
    if (!times) continue;
    double t = std::clamp(best_improvement_time(tour, alpha(c), d_s, n), times->from, times->to);
    std::size_t in = profiles.class_of(tour.expected_length(d_s, n, t) / static_cast<double>(k));
    if (in != c) {  // held at a bound its rounding put outside: just inside it
      t = t == times->from ? std::min(times->to, t * (1 + 1e-12) + 1e-300)
                           : std::max(times->from, t * (1 - 1e-12));
      in = profiles.class_of(tour.expected_length(d_s, n, t) / static_cast<double>(k));
    }
    const double value = t + alpha(in) * tour.expected_length(d_s, n, t);
    if (value < best_value) {
      best_t = t;
      best_value = value;
      best_class = in;
    }
  }
  if (!(best_t > 0) || given.predicted_completion <= best_value) return given;
  const double leg_length = tour.expected_length(d_s, n, best_t) / static_cast<double>(k);
  const PathProfile& profile = profiles.profiles[best_class];
  detail::TimelineBuilder builder(profile, SchedulerId::pr2);
  builder.add_tour_improvement(best_t);
  for (const LegPlan& leg : per_unit[best_class].legs)
    builder.add_leg(leg_length, leg.deliberation * leg_length, true);
  return builder.finish();
}

}  // namespace courier::scheduling
