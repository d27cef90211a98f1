// Pr-III: never worse than Pr-II or Pr-I, feasible, and the best prefix by an
// independent evaluation of every prefix.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/pr3.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

int instances(int n) { return testing::sanitized() ? n / 10 : n; }

struct Instance {
  PathProfile profile;
  std::vector<double> legs;
  TourProfile tour;
};

Instance random_instance(Draw& draw) {
  PathProfile p = draw.uniform() < 0.5 ? testing::random_paper_profile(draw)
                                       : testing::random_convex_profile(draw);
  std::vector<double> legs = testing::random_legs(draw, 25);
  double d_s = 0;
  for (double d : legs) d_s += d;
  TourProfile tour(d_s * draw.uniform(0.3, 1.0), draw.uniform(0.05, 0.6), draw.decades(-2, 1));
  return {std::move(p), std::move(legs), std::move(tour)};
}

// Minimum of a convex function on [lo, hi]: a grid, then golden-section
// search around the best grid point. Generic, independent of pr3's closed forms.
template <typename F>
std::pair<double, double> argmin(F f, double lo, double hi) {
  const int grid = 40;
  double best_x = lo, best = f(lo);
  for (int g = 1; g <= grid; ++g) {
    const double x = lo + (hi - lo) * g / grid;
    const double v = f(x);
    if (v < best) best = v, best_x = x;
  }
  double a = std::max(lo, best_x - (hi - lo) / grid), b = std::min(hi, best_x + (hi - lo) / grid);
  for (int it = 0; it < 60; ++it) {
    const double x1 = b - 0.618 * (b - a), x2 = a + 0.618 * (b - a);
    if (f(x1) < f(x2))
      b = x2;
    else
      a = x1;
  }
  const double x = (a + b) / 2, v = f(x);
  return v < best ? std::pair{x, v} : std::pair{best_x, best};
}

template <typename F>
double minimise(F f, double lo, double hi) {
  return argmin(f, lo, hi).second;
}

// Completion of the prefix with total deliberation D placed latest-first
// (legs from the back fully planned), robot and processor as early as possible.
std::pair<double, double> latest_first(const PathProfile& p, const std::vector<double>& legs,
                                       double total) {
  std::vector<double> delta(legs.size(), 0.0);
  for (std::size_t i = legs.size(); i-- > 0 && total > 0;) {
    delta[i] = std::min(total, p.max_useful_deliberation(legs[i]));
    total -= delta[i];
  }
  double work = 0, end = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    work += delta[i];
    end = std::max(end, work) + p.travel_time(legs[i], delta[i]);
  }
  return {end, work};
}

// The model of pr3.hpp for prefix i, evaluated by numeric minimisation: for
// the paper's profile over the prefix's total deliberation (placed
// latest-first) and the extra wait at l_i; for a convex profile the prefix is
// its Sched-1 schedule. Pr-I of the equal legs is alpha times their length
// (tested in sched2_test).
double prefix_value(const Instance& in, std::size_t i) {
  const std::size_t k = in.legs.size();
  const std::vector<double> prefix(in.legs.begin(), in.legs.begin() + static_cast<long>(i));
  if (i == k) return sched1(in.profile, prefix).predicted_completion;
  double rest = 0;
  for (std::size_t l = i; l < k; ++l) rest += in.legs[l];
  if (rest <= in.tour.optimal_length()) return INFINITY;
  const std::size_t n = k - i + 1;
  const double alpha = sched1(in.profile, std::vector<double>(k - i, 1.0)).predicted_completion /
                       static_cast<double>(k - i);
  const double horizon = 30 * in.tour.exchange_time() / in.tour.lambda_for(n);
  auto after = [&](double q) {  // the rest once at l_i with q seconds of improvement done
    const auto [w, v] =
        argmin([&](double x) { return x + alpha * in.tour.expected_length(rest, n, q + x); }, 0.0,
               horizon);
    // No improvement at all is the unimproved suffix priced as equal legs: not a plan.
    return q + w > 1e-9 * horizon ? v : INFINITY;
  };
  if (i == 0) return after(0);
  if (in.profile.segments() == 1) {
    double caps = 0;
    for (double d : prefix) caps += in.profile.max_useful_deliberation(d);
    return minimise(
        [&](double total) {
          const auto [end, work] = latest_first(in.profile, prefix, total);
          return end + after(end - work);
        },
        0.0, caps);
  }
  const Schedule s = sched1(in.profile, prefix);
  double work = 0;
  for (const LegPlan& l : s.legs) work += l.deliberation;
  return s.predicted_completion + after(s.predicted_completion - work);
}

}  // namespace

TEST_CASE("Pr-III is feasible and never worse in expectation than Pr-II or Pr-I") {
  Draw draw(0x33);
  int strictly_better = 0;
  for (int n = 0; n < instances(500); ++n) {
    const Instance in = random_instance(draw);
    INFO("instance " << n);
    const Schedule s = pr3(in.profile, in.legs, in.tour);
    const auto problem = check_feasible(s, in.profile);
    INFO(problem.value_or(""));
    REQUIRE_FALSE(problem.has_value());
    const double two = sched2(in.profile, in.legs, in.tour).predicted_completion;
    const double one = sched1(in.profile, in.legs).predicted_completion;
    CHECK(s.predicted_completion <= two * (1 + 1e-12));
    CHECK(s.predicted_completion <= one * (1 + 1e-12));
    if (s.predicted_completion < std::min(one, two) * (1 - 1e-6)) ++strictly_better;
  }
  CHECK(strictly_better > 0);  // interleaving does pay on some instances
}

TEST_CASE("Pr-III picks the best prefix of its model, each prefix evaluated independently") {
  Draw draw(0x44);
  for (int n = 0; n < instances(500); ++n) {
    const Instance in = random_instance(draw);
    INFO("instance " << n);
    double want = INFINITY;
    for (std::size_t i = 0; i <= in.legs.size(); ++i) want = std::min(want, prefix_value(in, i));
    const Schedule s = pr3(in.profile, in.legs, in.tour);
    CHECK(s.predicted_completion <= want * (1 + 1e-9));
    CHECK(s.predicted_completion >= want * (1 - 1e-8));
  }
}

TEST_CASE("Pr-III improves the suffix with the processor's idle time during the prefix") {
  // c = 0.5 < 1: planning is poor value, the processor idles while the robot
  // drives, and the long unimproved suffix is worth improving meanwhile.
  const PathProfile p = PathProfile::paper(1, 3, 4, 1);
  const std::vector<double> legs{10, 10, 40, 35, 50, 45, 30, 44};
  const TourProfile tour(100.0, 0.29, 10.0);
  const Schedule s = pr3(p, legs, tour);
  REQUIRE_FALSE(check_feasible(s, p).has_value());
  CHECK(s.prefix > 0);
  CHECK(s.tour_improvement > 0);
  CHECK(s.predicted_completion < sched2(p, legs, tour).predicted_completion);
  for (std::size_t i = 0; i < s.legs.size(); ++i) CHECK(s.legs[i].expected == (i >= s.prefix));
}

}  // namespace courier::scheduling
