// Sched-2 (Pr-II): linearity of Pr-I in the length of equal legs, and the
// closed-form improvement time against a fine numeric minimisation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

PathProfile random_profile(Draw& draw) {
  return draw.uniform() < 0.5 ? testing::random_paper_profile(draw)
                              : testing::random_convex_profile(draw);
}

TourProfile random_tour(Draw& draw, double d_s) {
  return TourProfile(d_s * draw.uniform(0.3, 1.0), draw.uniform(0.05, 0.6), draw.decades(-2, 1));
}

// t + Sched-1(k equal legs of g(t)/k), by Sched-1 itself (not alpha).
double expected_completion(const PathProfile& p, const TourProfile& tour, double d_s, std::size_t k,
                           double t) {
  const std::vector<double> legs(k, tour.expected_length(d_s, k + 1, t) / static_cast<double>(k));
  return t + sched1(p, legs).predicted_completion;
}

// Grid over [0, 30 t0/lambda] and golden-section refinement around the best
// grid point: a generic minimiser, independent of the closed form. Returns
// {t, value}.
std::pair<double, double> numeric_minimum(const PathProfile& p, const TourProfile& tour, double d_s,
                                          std::size_t k) {
  const double horizon = 30 * tour.exchange_time() / tour.lambda_for(k + 1);
  const int grid = 200;
  double best_t = 0, best = expected_completion(p, tour, d_s, k, 0);
  for (int g = 1; g <= grid; ++g) {
    const double t = horizon * g / grid;
    const double v = expected_completion(p, tour, d_s, k, t);
    if (v < best) best = v, best_t = t;
  }
  double lo = std::max(0.0, best_t - horizon / grid), hi = best_t + horizon / grid;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
    if (expected_completion(p, tour, d_s, k, a) < expected_completion(p, tour, d_s, k, b))
      hi = b;
    else
      lo = a;
  }
  const double t = (lo + hi) / 2, v = expected_completion(p, tour, d_s, k, t);
  return v < best ? std::pair{t, v} : std::pair{best_t, best};
}

int instances(int n) { return testing::sanitized() ? n / 10 : n; }

}  // namespace

TEST_CASE("Pr-I of k equal legs is linear in their length: alpha k L") {
  Draw draw(0x11);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile p = random_profile(draw);
    const std::size_t k = static_cast<std::size_t>(draw.integer(1, 40));
    const double alpha = pr1_per_length(p, k);
    const double length = draw.decades(-1, 2.5);
    const std::vector<double> legs(k, length);
    CHECK(sched1(p, legs).predicted_completion ==
          doctest::Approx(alpha * static_cast<double>(k) * length).epsilon(1e-9));
  }
}

TEST_CASE(
    "Sched-2's expected completion equals a fine numeric minimisation of the same expectation") {
  Draw draw(0x22);
  int improved = 0;
  for (int n = 0; n < instances(600); ++n) {
    const PathProfile p = random_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 20);
    double d_s = 0;
    for (double d : legs) d_s += d;
    if (d_s == 0) continue;
    const TourProfile tour = random_tour(draw, d_s);
    const Schedule s = sched2(p, legs, tour);
    INFO("instance " << n);
    const auto problem = check_feasible(s, p);
    INFO(problem.value_or(""));
    REQUIRE_FALSE(problem.has_value());
    const double given = sched1(p, legs).predicted_completion;
    // Boddy & Dean's rule: delta' = 0 (plan the given tour) when the best
    // improvement time is 0 or Sched-1 on the given tour is no worse.
    const auto [t, value] = numeric_minimum(p, tour, d_s, legs.size());
    const double want = t > 1e-9 * value ? std::min(given, value) : given;
    CHECK(s.predicted_completion <= want * (1 + 1e-9));
    CHECK(s.predicted_completion >= want * (1 - 1e-7));
    if (s.tour_improvement > 0) {
      ++improved;
      CHECK(std::all_of(s.legs.begin(), s.legs.end(), [](const LegPlan& l) { return l.expected; }));
    }
  }
  CHECK(improved > 0);  // the sample exercises both branches
}

TEST_CASE("Sched-2 plans the given tour (delta' = 0) when improving cannot pay") {
  const PathProfile p = PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs{10, 4, 7};
  // Already optimal (D* = D_S): nothing to gain.
  const Schedule a = sched2(p, legs, TourProfile(21.0, 0.29, 0.2));
  CHECK(a.tour_improvement == 0);
  CHECK(a.predicted_completion == doctest::Approx(26.0));
  // Exchanges so slow that the best wait is not worth it.
  const Schedule b = sched2(p, legs, TourProfile(20.0, 0.29, 1000.0));
  CHECK(b.tour_improvement == 0);
  CHECK(b.scheduler == SchedulerId::pr2);
  CHECK_FALSE(b.legs[0].expected);
}

TEST_CASE("Sched-2 improves a long detour and labels the legs as the expected tour") {
  const PathProfile p = PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs{40, 35, 50, 45};
  const TourProfile tour(60.0, 0.29, 0.2);
  const Schedule s = sched2(p, legs, tour);
  REQUIRE_FALSE(check_feasible(s, p).has_value());
  CHECK(s.tour_improvement > 0);
  CHECK(s.predicted_completion < sched1(p, legs).predicted_completion);
  REQUIRE(s.processor.front().kind == SliceKind::tour);
  CHECK(s.processor.front().end == doctest::Approx(s.tour_improvement));
  for (const LegPlan& leg : s.legs) {
    CHECK(leg.expected);
    CHECK(leg.distance == doctest::Approx(s.legs[0].distance));
  }
}

TEST_CASE("Sched-2 refuses an uncalibrated lambda instead of inventing one") {
  const PathProfile p = PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs(39, 5.0);  // n = 40 locations
  const TourProfile tour(100.0, {{10, 0.5}, {30, 0.2}}, 0.2);
  CHECK_THROWS_WITH_AS(sched2(p, legs, tour), "no lambda for n = 40: calibrated for 10..30",
                       std::invalid_argument);
}

}  // namespace courier::scheduling
