// Prediction intervals on synthetic spreads where the truth is known: when
// legs really vary as the spread says, the central 90% interval covers about
// 90% of completions; with no spread it collapses onto the prediction.
#include "tools/runs/prediction_interval.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "scheduling/scheduler.hpp"
#include "sim/rng.hpp"
#include "tools/scenario/quantile.hpp"

namespace {

using namespace courier;

// The interval alone.
std::optional<std::array<double, 2>> prediction_interval(const scheduling::Schedule& schedule,
                                                         const LegSpread* spread, double cost,
                                                         const scheduling::PathProfile& profile) {
  const std::optional<CompletionDraws> draws = completion_draws(schedule, spread, cost, profile);
  if (!draws) return std::nullopt;
  return draws->interval;
}

// Legs whose travel multipliers are evenly spread over [lo, hi] at every
// budget, and whose plans never complete early (the allotment is all used).
LegSpread uniform_spread(double lo, double hi) {
  LegSpread s;
  s.class_bounds = {20};
  s.budgets = {0, 1, 4};
  std::vector<LegSpread::Leg> legs;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const double m = lo + (hi - lo) * (i + 0.5) / n;
    legs.push_back({1e9, {m, m, m}});
  }
  s.legs.assign(2, legs);
  return s;
}

// The completion of `schedule` when leg i's travel is scaled by m[i] (the
// same timeline rules as the interval: wait for planning, then drive).
double completion(const scheduling::Schedule& schedule, const std::vector<double>& m) {
  std::vector<double> planned(schedule.legs.size(), 0.0);
  for (const auto& slice : schedule.processor)
    if (slice.kind == scheduling::SliceKind::path)
      planned[slice.leg] = std::max(planned[slice.leg], slice.end);
  double arrival = 0;
  for (std::size_t i = 0; i < schedule.legs.size(); ++i) {
    const auto& leg = schedule.legs[i];
    const double begin = std::max(i == 0 ? leg.begin : arrival, planned[i]);
    arrival = begin + (leg.end - leg.begin) * m[i];
  }
  return arrival;
}

}  // namespace

TEST_CASE("the 90% interval covers about 90% of completions drawn from the true spread") {
  const auto profile = scheduling::PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs{12, 30, 7, 25, 40, 9, 18, 33};
  const scheduling::Schedule schedule =
      scheduling::make_schedule("pr1", profile, legs, std::nullopt);
  const LegSpread spread = uniform_spread(0.6, 1.8);
  const auto interval = prediction_interval(schedule, &spread, 0.25, profile);
  REQUIRE(interval);
  CHECK((*interval)[0] < (*interval)[1]);
  Rng truth(987654321);  // another stream than the interval's
  int covered = 0;
  const int n = 4000;
  for (int t = 0; t < n; ++t) {
    std::vector<double> m;
    for (std::size_t i = 0; i < legs.size(); ++i) m.push_back(0.6 + 1.2 * truth.uniform());
    const double c = completion(schedule, m);
    covered += (*interval)[0] <= c && c <= (*interval)[1] ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / n;
  CHECK(coverage > 0.87);
  CHECK(coverage < 0.93);
}

TEST_CASE("an interval's ends are rounded outward: an outcome equal to one in reals is inside") {
  // 0.1 + 0.2 rounds above 0.3: a run that meets the draws' floor exactly,
  // summed in another order, must still lie in the interval.
  const double floor = 0.1 + 0.2, outcome = 0.3;
  REQUIRE(floor > outcome);
  const auto [low, high] = rounded_outward(floor, floor);
  CHECK(low <= outcome);
  CHECK(high >= floor);
  CHECK(high - low <= 2.5e-9 * floor);  // the rounding, nothing more
  const auto [below, above] = rounded_outward(-2.0, 5.0);
  CHECK(below < -2.0);
  CHECK(above > 5.0);
  CHECK(above - below < 7.0 + 1e-8);
}

TEST_CASE("a spread of exactly 1 gives the prediction itself; none gives no interval") {
  const auto profile = scheduling::PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs{10, 4, 7};
  const scheduling::Schedule schedule =
      scheduling::make_schedule("pr1", profile, legs, std::nullopt);
  const LegSpread exact = uniform_spread(1, 1);
  const auto interval = prediction_interval(schedule, &exact, 0.25, profile);
  REQUIRE(interval);
  CHECK((*interval)[0] == doctest::Approx(schedule.predicted_completion));
  CHECK((*interval)[1] == doctest::Approx(schedule.predicted_completion));
  // Plans that complete at once: the robot leaves earlier than scheduled.
  LegSpread quick = exact;
  for (auto& cls : quick.legs)
    for (auto& leg : cls) leg.complete = 0;
  const auto early = prediction_interval(schedule, &quick, 0.25, profile);
  REQUIRE(early);
  CHECK((*early)[1] < schedule.predicted_completion);
  CHECK_FALSE(prediction_interval(schedule, nullptr, 0.25, profile));
  // Wider spread, wider interval, and the same bytes every time.
  const LegSpread wide = uniform_spread(0.5, 2.5);
  const auto a = prediction_interval(schedule, &wide, 0.25, profile);
  const auto b = prediction_interval(schedule, &wide, 0.25, profile);
  REQUIRE(a);
  CHECK(*a == *b);
  CHECK((*a)[1] - (*a)[0] > 0.5 * schedule.predicted_completion);
}

TEST_CASE(
    "a plan complete before its allotment ends is driven at the profile's full-planning travel") {
  // Every plan completes at once and every leg travels exactly as expected:
  // the robot drives the legs back to back from time 0, each at the travel
  // of a complete plan, not at the (slower) travel of its allotment.
  // Planning costs more than it saves (tau_pt = 4): allotments are partial.
  const auto profile = scheduling::PathProfile::paper(1, 3, 4, 1);
  const std::vector<double> legs{10, 4, 7, 22};
  const scheduling::Schedule schedule =
      scheduling::make_schedule("pr1", profile, legs, std::nullopt);
  LegSpread quick = uniform_spread(1, 1);
  quick.budgets = {0, 4, 16};  // the last: 4 s per cell at 0.25 s, planned to completion
  for (auto& cls : quick.legs)
    for (auto& leg : cls) leg.complete = 0;
  double driven = 0;
  for (const double d : legs) driven += d * profile.per_cell_travel(1e9);
  const auto interval = prediction_interval(schedule, &quick, 0.25, profile);
  REQUIRE(interval);
  CHECK((*interval)[0] == doctest::Approx(driven));
  CHECK((*interval)[1] == doctest::Approx(driven));
  CHECK(driven < schedule.predicted_completion);
}

TEST_CASE("a closed loop's profile in expected use: travel at the planning legs use, and back") {
  // Legs of one class needing 1, 2, ..., 8 expansions per cell to complete.
  LegSpread spread;
  spread.budgets = {0, 1, 4};
  for (int k = 1; k <= 8; ++k) {
    LegSpread::Leg leg;
    leg.complete = k;
    leg.travel = {1, 1, 1};
    spread.legs.resize(1);
    spread.legs[0].push_back(leg);
  }
  const double cost = 0.5, d = 10;  // 0.5 s an expansion: needs 0.5 .. 4 s per cell
  const auto p = scheduling::PathProfile::piecewise({{0, 3}, {1, 2}, {2, 1.5}, {3, 1.3}});
  auto used = [&](double x) {  // E[min(x, need)] per cell, by hand
    double sum = 0;
    for (int k = 1; k <= 8; ++k) sum += std::min(x, k * cost);
    return sum / 8;
  };
  const scheduling::PathProfile q = expected_use_profile(spread, p, cost, d);
  // Each breakpoint moves to the planning used there, keeping its travel.
  for (const auto& b : p.breakpoints()) CHECK(q.per_cell_travel(used(b.x)) == doctest::Approx(b.y));
  CHECK(q.breakpoints().back().x < p.breakpoints().back().x);
  CHECK(q.complete_at() == doctest::Approx(used(1e9)));  // 2.25 s per cell
  // The allotment under which a leg uses that much, seconds for the leg.
  for (double x : {0.25, 0.5, 1.3, 2.0, 3.1, 3.9})
    CHECK(allotment_for_use(spread, cost, d, used(x) * d) == doctest::Approx(x * d));
  CHECK(allotment_for_use(spread, cost, d, used(1e9) * d) == doctest::Approx(4 * d));
  // No measured legs: unchanged.
  const LegSpread none;
  CHECK(expected_use_profile(none, p, cost, d).breakpoints().size() == p.breakpoints().size());
  CHECK(allotment_for_use(none, cost, d, 7.0) == 7.0);
}

TEST_CASE("the draws' expected wait: E[max(plan end, arrival)] exceeds the max of expectations") {
  // Leg 1 is planned for 10 s while the robot drives leg 0, whose expected
  // travel is 10 s: the schedule's timeline has no wait. Leg 0 really takes
  // 5 or 15 s, each half the time, and leg 1's plan never completes early,
  // so the robot waits 5 s half the time: 2.5 s expected.
  const auto profile = scheduling::PathProfile::piecewise({{0, 1}, {1, 0.5}});
  scheduling::Schedule schedule;
  schedule.scheduler = scheduling::SchedulerId::pr1;
  schedule.legs = {{10, 0, {}, 0, 10}, {10, 10, {}, 10, 10 + 10 * profile.per_cell_travel(1)}};
  schedule.processor = {{scheduling::SliceKind::path, 1, 0, 10}};
  schedule.predicted_completion = schedule.legs[1].end;
  LegSpread spread;
  spread.budgets = {0, 4};
  spread.legs.assign(1, {{1e9, {0.5, 0.5}}, {1e9, {1.5, 1.5}}});
  const std::optional<CompletionDraws> draws = completion_draws(schedule, &spread, 1, profile);
  REQUIRE(draws);
  REQUIRE(draws->waits.size() == 2);
  CHECK(draws->waits[0] == 0);
  CHECK(draws->waits[1] == doctest::Approx(2.5).epsilon(0.06));
  // The legs' multipliers are the same at every budget: no spread, no wait.
  spread.legs.assign(1, {{1e9, {1, 1}}});
  CHECK(completion_draws(schedule, &spread, 1, profile)->waits[1] == 0);
  // Plans that complete at once (no planning needed): the robot never waits
  // for leg 1, although the schedule set 10 s aside for it.
  spread.legs.assign(1, {{0, {0.5, 0.5}}, {0, {1.5, 1.5}}});
  CHECK(completion_draws(schedule, &spread, 1, profile)->waits[1] == 0);
}

TEST_CASE("an expected improved tour is drawn as a real one: its length spread, its legs unequal") {
  // Two expected legs of 10 cells, no planning, travel 1 s a cell: the
  // schedule predicts 20 s. Legs travel exactly as expected (multiplier 1).
  const auto profile = scheduling::PathProfile::piecewise({{0, 1}, {1, 0.5}});
  scheduling::Schedule schedule;
  schedule.scheduler = scheduling::SchedulerId::pr2;
  schedule.legs = {{10, 0, {}, 0, 10, true}, {10, 0, {}, 10, 20, true}};
  schedule.predicted_completion = 20;
  LegSpread spread;
  spread.budgets = {0, 4};
  spread.legs.assign(1, {{1e9, {1, 1}, 4}, {1e9, {1, 1}, 16}});
  // The tour model's residual uniform on [0.8, 1.2] (two quantiles): the
  // completion is 20 x it, so the central 90% is [16.4, 23.6].
  const std::vector<double> residuals{0.8, 1.2};
  const auto draws = completion_draws(schedule, &spread, 1, profile, {}, false, residuals);
  REQUIRE(draws);
  CHECK(draws->interval[0] == doctest::Approx(16.4).epsilon(0.01));
  CHECK(draws->interval[1] == doctest::Approx(23.6).epsilon(0.01));
  // Without a residual the drawn legs (4 and 16 cells, in any mix) are
  // scaled to add up to the expected tour: every draw takes 20 s.
  const auto fixed = completion_draws(schedule, &spread, 1, profile);
  REQUIRE(fixed);
  CHECK(fixed->interval[0] == doctest::Approx(20));
  CHECK(fixed->interval[1] == doctest::Approx(20));
  // Unequal legs matter once travel depends on length: multipliers of 2 on
  // the short leg's kind and 1 on the long one's widen the interval.
  spread.legs.assign(1, {{1e9, {2, 2}, 4}, {1e9, {1, 1}, 16}});
  const auto unequal = completion_draws(schedule, &spread, 1, profile);
  REQUIRE(unequal);
  CHECK(unequal->interval[1] - unequal->interval[0] > 5);
  // Legs known in advance (pr1's) are neither resized nor scaled by the
  // tour model's residual.
  for (auto& leg : schedule.legs) leg.expected = false;
  schedule.scheduler = scheduling::SchedulerId::pr1;
  const auto given = completion_draws(schedule, &spread, 1, profile, {}, false, residuals);
  REQUIRE(given);
  CHECK(given->interval == completion_draws(schedule, &spread, 1, profile)->interval);
}

namespace {

// Three classes of d (up to 15, up to 30, beyond) whose travel multipliers
// spread around 1 by a half-width of their own at each budget (0, 1 and 4
// expansions per cell), narrow for short legs and wide for long ones, and
// not monotone in the budget: a leg drawn from the wrong class, or at the
// wrong place between two budgets, gets the wrong spread. Each sampled leg
// sits at the same quantile u of its class at every budget (multiplier
// 1 + h (2u - 1)), so between budgets its multiplier is that of the
// interpolated half-width.
const double kHalfWidth[3][3] = {{0.02, 0.06, 0.03}, {0.10, 0.35, 0.15}, {0.20, 0.85, 0.30}};
const std::vector<double> kBudgets{0, 1, 4};

LegSpread class_spread() {
  LegSpread s;
  s.class_bounds = {15, 30};
  s.budgets = kBudgets;
  const int n = 1000;
  s.legs.resize(3);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) / n;
      std::vector<double> travel;
      for (const double h : kHalfWidth[c]) travel.push_back(1 + h * (2 * u - 1));
      s.legs[static_cast<std::size_t>(c)].push_back({1e9, travel});
    }
  return s;
}

// The half-width of class c at e expansions per cell, by hand.
double half_width(int c, double e) {
  const double* h = kHalfWidth[c];
  if (e <= kBudgets[0]) return h[0];
  if (e >= kBudgets[2]) return h[2];
  const int j = e <= kBudgets[1] ? 0 : 1;
  const double f = (e - kBudgets[j]) / (kBudgets[j + 1] - kBudgets[j]);
  return (1 - f) * h[j] + f * h[j + 1];
}

}  // namespace

TEST_CASE(
    "with classes of their own and per-budget spreads, the 90% interval covers about 90% of "
    "completions whose legs are drawn per class at the leg's budget") {
  const auto profile = scheduling::PathProfile::paper(1, 3, 0.5, 1);
  const double cost = 0.25;
  // Leg lengths in all three classes, two of them on a class bound.
  const std::vector<double> legs{12, 30, 7, 25, 40, 9, 15, 33, 52, 18};
  const scheduling::Schedule schedule =
      scheduling::make_schedule("pr1", profile, legs, std::nullopt);
  // The truth: leg i's class by hand, its budget (expansions per cell) from
  // its allotment, and its multiplier drawn there.
  std::vector<int> cls;
  std::vector<double> h;
  int between = 0;
  for (const auto& leg : schedule.legs) {
    const int c = leg.distance <= 15 ? 0 : leg.distance <= 30 ? 1 : 2;
    const double e = leg.deliberation / cost / leg.distance;
    between += e > kBudgets[0] && e < kBudgets[2] && e != kBudgets[1] ? 1 : 0;
    cls.push_back(c);
    h.push_back(half_width(c, e));
  }
  REQUIRE(between >= 5);  // most legs fall between budgets: interpolation matters
  const LegSpread spread = class_spread();
  const auto interval = prediction_interval(schedule, &spread, cost, profile);
  REQUIRE(interval);
  Rng truth(246813579);  // another stream than the interval's
  int below = 0, above = 0;
  const int n = 6000;
  for (int t = 0; t < n; ++t) {
    std::vector<double> m;
    for (std::size_t i = 0; i < legs.size(); ++i) m.push_back(1 + h[i] * (2 * truth.uniform() - 1));
    const double c = completion(schedule, m);
    below += c < (*interval)[0] ? 1 : 0;
    above += c > (*interval)[1] ? 1 : 0;
  }
  // Each tail holds about 5% (binomial sd 0.28% at n = 6000; the interval's
  // own 2000 draws add about as much).
  CHECK(below > 0.035 * n);
  CHECK(below < 0.065 * n);
  CHECK(above > 0.035 * n);
  CHECK(above < 0.065 * n);
  // The width is the classes' own: with every leg drawn from the widest
  // class, or the narrowest, the interval is another.
  LegSpread all_wide = spread, all_narrow = spread;
  all_wide.legs = {spread.legs[2], spread.legs[2], spread.legs[2]};
  all_narrow.legs = {spread.legs[0], spread.legs[0], spread.legs[0]};
  const auto wide = prediction_interval(schedule, &all_wide, cost, profile);
  const auto narrow = prediction_interval(schedule, &all_narrow, cost, profile);
  const double width = (*interval)[1] - (*interval)[0];
  CHECK((*wide)[1] - (*wide)[0] > 1.1 * width);
  CHECK((*narrow)[1] - (*narrow)[0] < 0.8 * width);
}

namespace {

// Two measured legs, each drawn half the time: A completes after 2
// expansions per cell and then travels 0.8 of the prediction, B after 6 and
// travels 1.2 of it (the last budget's multipliers: plans until complete).
LegSpread two_legs() {
  LegSpread s;
  s.budgets = {0, 4};
  s.legs.assign(1, {{2, {1.4, 0.8}}, {6, {1.6, 1.2}}});
  return s;
}

// Legs of 10 and 20 cells planned until complete, predicted to travel 10 and
// 20 s, the processor from time 0.
scheduling::Schedule until_complete(const char* scheduler) {
  scheduling::Schedule s;
  s.scheduler = scheduling::find_scheduler(scheduler)->id;
  s.legs = {{10, 20, {}, 20, 30, false, true}, {20, 40, {}, 70, 90, false, true}};
  s.processor = {{scheduling::SliceKind::path, 0, 0, 20}, {scheduling::SliceKind::path, 1, 30, 70}};
  s.predicted_completion = 90;
  return s;
}

}  // namespace

TEST_CASE(
    "greedy and plan-first by hand: planning every path whole, the completion is the planning "
    "plus the travel, and they wait for it on arrival or before the first leg") {
  // At 0.5 s an expansion leg 1 (10 cells) plans 10 s and travels 8 s (A)
  // or plans 30 s and travels 12 s (B); leg 2 (20 cells) 20 + 16 s or
  // 60 + 24 s. Both baselines end after all the planning and all the travel:
  // 54, 78, 102 or 126 s, a quarter of the draws each, so the central 90% is
  // [54, 126].
  const LegSpread spread = two_legs();
  const auto profile = scheduling::PathProfile::paper(1, 3, 0.5, 1);
  for (const char* scheduler : {"greedy", "plan-first"}) {
    CAPTURE(scheduler);
    const auto draws = completion_draws(until_complete(scheduler), &spread, 0.5, profile);
    REQUIRE(draws);
    CHECK(draws->interval[0] == doctest::Approx(54));
    CHECK(draws->interval[1] == doctest::Approx(126));
    REQUIRE(draws->waits.size() == 2);
    // greedy waits each leg's own planning (20 and 40 s expected); plan-first
    // waits all of it (60 s) before the first leg and never after.
    const bool greedy = std::string(scheduler) == "greedy";
    CHECK(draws->waits[0] == doctest::Approx(greedy ? 20 : 60).epsilon(0.05));
    CHECK(draws->waits[1] == doctest::Approx(greedy ? 40 : 0).epsilon(0.05));
  }
  // pr1's timeline on the same legs overlaps leg 2's planning with leg 1's
  // travel: it ends earlier in the best draw (10 + 20 + 16 = 46 s).
  scheduling::Schedule overlapped = until_complete("pr1");
  const auto draws = completion_draws(overlapped, &spread, 0.5, profile);
  REQUIRE(draws);
  CHECK(draws->interval[0] == doctest::Approx(46));
}
