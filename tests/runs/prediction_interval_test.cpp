// Prediction intervals on synthetic spreads where the truth is known: when
// legs really vary as the spread says, the central 90% interval covers about
// 90% of completions; with no spread it collapses onto the prediction.
#include "tools/runs/prediction_interval.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "scheduling/scheduler.hpp"
#include "sim/rng.hpp"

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
  schedule.scheduler = "pr1";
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
  schedule.scheduler = "pr2";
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
  schedule.scheduler = "pr1";
  const auto given = completion_draws(schedule, &spread, 1, profile, {}, false, residuals);
  REQUIRE(given);
  CHECK(given->interval == completion_draws(schedule, &spread, 1, profile)->interval);
}
