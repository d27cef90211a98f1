#include "scheduling/sched2.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace courier::scheduling
