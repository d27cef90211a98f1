// Sched-2 (Pr-II): linearity of Pr-I in the length of equal legs, and the
// closed-form improvement time against a fine numeric minimisation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/expected_use.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/leg_spread.hpp"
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

// A random partition of leg lengths into 1..3 classes, each its own profile.
LengthProfiles random_classes(Draw& draw, double typical_leg) {
  LengthProfiles p;
  const int classes = 1 + static_cast<int>(draw.uniform() * 3);
  for (int c = 1; c < classes; ++c)
    p.bounds.push_back(typical_leg * draw.uniform(0.3, 1.2) * c / (classes - 1));
  std::sort(p.bounds.begin(), p.bounds.end());
  for (int c = 0; c < classes; ++c) p.profiles.push_back(random_profile(draw));
  return p;
}

// h(t) by Sched-1 itself on k equal legs of g(t)/k, with their class's profile.
double expected_completion(const LengthProfiles& p, const TourProfile& tour, double d_s,
                           std::size_t k, double t) {
  const double leg = tour.expected_length(d_s, k + 1, t) / static_cast<double>(k);
  return expected_completion(p.of(leg), tour, d_s, k, t);
}

void check_same(const Schedule& a, const Schedule& b) {
  CHECK(a.predicted_completion == b.predicted_completion);
  CHECK(a.tour_improvement == b.tour_improvement);
  REQUIRE(a.legs.size() == b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    CHECK(a.legs[i].distance == b.legs[i].distance);
    CHECK(a.legs[i].deliberation == b.legs[i].deliberation);
    CHECK(a.legs[i].begin == b.legs[i].begin);
    CHECK(a.legs[i].end == b.legs[i].end);
    CHECK(a.legs[i].expected == b.legs[i].expected);
  }
}

}  // namespace

TEST_CASE("Sched-2 with one class of leg length is Sched-2, exactly") {
  Draw draw(23);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile p = random_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 12);
    double d_s = 0;
    for (double d : legs) d_s += d;
    const TourProfile tour = random_tour(draw, d_s);
    check_same(sched2(LengthProfiles{{}, {p}}, legs, tour), sched2(p, legs, tour));
  }
}

TEST_CASE("Sched-2 by class of leg length is the least of h over t, each leg on its class") {
  Draw draw(29);
  int improved = 0;
  for (int n = 0; n < instances(150); ++n) {
    const std::vector<double> legs = testing::random_legs(draw, 10);
    const std::size_t k = legs.size();
    double d_s = 0;
    for (double d : legs) d_s += d;
    const TourProfile tour = random_tour(draw, d_s);
    const LengthProfiles p = random_classes(draw, d_s / static_cast<double>(k));
    const Schedule s = sched2(p, legs, tour);
    // Independent: h on a fine grid of t (h jumps where g(t)/k crosses a
    // bound, so no local search); as Sched-2 decides, the given tour (each
    // leg on its own class) where h is least at t = 0 or no better.
    std::vector<PathProfile> own;
    for (const double d : legs) own.push_back(p.of(d));
    const double given = sched1(own, legs).predicted_completion;
    const double horizon = 30 * tour.exchange_time() / tour.lambda_for(k + 1);
    double best = expected_completion(p, tour, d_s, k, 0), best_t = 0;
    for (int g = 1; g <= 3000; ++g) {
      const double v = expected_completion(p, tour, d_s, k, horizon * g / 3000);
      if (v < best) best = v, best_t = horizon * g / 3000;
    }
    best = best_t > 0 ? std::min(best, given) : given;
    INFO("instance " << n << " k " << k << " classes " << p.classes() << " t " << s.tour_improvement
                     << " t* " << best_t);
    CHECK(s.predicted_completion <= best * (1 + 1e-9) + 1e-9);
    if (s.tour_improvement > 0) {
      ++improved;
      // Its value is h at its own t, its legs on their class's profile.
      CHECK(s.predicted_completion ==
            doctest::Approx(expected_completion(p, tour, d_s, k, s.tour_improvement)));
      REQUIRE_FALSE(check_feasible(s, p.of(s.legs[0].distance)).has_value());
    }
  }
  CHECK(improved > 0);
}

TEST_CASE("priced by expected use, Sched-2 sets aside only what legs that complete early use") {
  // Every measured leg completes at 2 expansions per cell, at 0.3 s an
  // expansion: 0.6 s per cell, where the profile's allotment is up to 3 s.
  const double cost = 0.3, need = 2 * cost;
  LegSpread spread;
  spread.budgets = {1, 2, 4};
  spread.legs = {std::vector<LegSpread::Leg>(10, {.complete = 2, .travel = {1, 1, 1}})};
  const PathProfile p = PathProfile::piecewise({{0, 2.4}, {1, 1.6}, {3, 1.2}});
  const std::vector<double> legs{40, 35, 50, 45, 38, 42};
  const TourProfile tour(120.0, 0.29, 0.2);
  const PathProfile by_use = expected_use_profile(spread, p, cost, 40);
  // The whole profile in use: planning until complete uses 0.6 s per cell.
  CHECK(by_use.breakpoints().back().x == doctest::Approx(need));
  const Schedule allotted = sched2(p, legs, tour);
  const Schedule used = sched2(LengthProfiles{{}, {by_use}}, legs, tour);
  REQUIRE(allotted.tour_improvement > 0);
  REQUIRE(used.tour_improvement > 0);
  double set_aside = 0, allotted_total = 0;
  for (const LegPlan& leg : used.legs) {
    CHECK(leg.expected);
    CHECK(leg.deliberation <= need * leg.distance * (1 + 1e-12));  // never more than is used
    CHECK(leg.deliberation > 0);
    set_aside += leg.deliberation;
  }
  bool beyond = false;  // the allotment sets aside more than a complete plan uses
  for (const LegPlan& leg : allotted.legs) {
    beyond = beyond || leg.deliberation > need * leg.distance * 1.01;
    allotted_total += leg.deliberation;
  }
  CHECK(beyond);
  CHECK(set_aside < allotted_total);
  // Planning is cheaper priced by use: the trade-off improves the tour less.
  CHECK(used.tour_improvement < allotted.tour_improvement);
}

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
