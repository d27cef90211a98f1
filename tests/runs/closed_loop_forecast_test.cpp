// A closed loop's own up-front prediction (tools/runs/closed_loop_forecast.hpp):
// its policy replayed on legs whose outcomes are known
// (scheduling/policy_replay.hpp) gives the hand-computed completion, a
// forecast whose legs cannot vary is that one replay exactly, and the
// forecast is the same bytes however often it is made.
#include "tools/runs/closed_loop_forecast.hpp"

#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include "scheduling/policy_replay.hpp"
#include "scheduling/sched1.hpp"

namespace courier {
namespace {

namespace sch = courier::scheduling;

constexpr double kCost = 0.1;  // seconds per expansion

// Planning buys 2 s of travel per s up to 1 s/cell: y(0) = 3, y(1) = 1.
const sch::PathProfile kProfile = sch::PathProfile::piecewise({{0.0, 3.0}, {1.0, 1.0}});

// One class of legs, all alike: `complete` expansions per cell to a complete
// plan, travel multipliers 1.5, 1.2, 1.1, 1.0 at 0, 5, 10 and 20 expansions
// per cell.
sch::LegSpread alike(double complete) {
  sch::LegSpread s;
  s.budgets = {0, 5, 10, 20};
  s.legs = {{{.complete = complete, .travel = {1.5, 1.2, 1.1, 1.0}, .distance = 10}}};
  return s;
}

std::shared_ptr<const sch::ClosedLoopPolicy> sched1_policy(double monitoring_cost = 0) {
  auto model = std::make_shared<const sch::ClosedLoopModel>(
      sch::ClosedLoopModel::Inputs{.profile = kProfile, .speed = 1.0});
  return std::make_shared<const sch::ClosedLoopPolicy>(
      model, sch::MonitorRule{.monitor = sch::Monitor::none, .monitoring_cost = monitoring_cost});
}

}  // namespace

TEST_CASE("legs that need no planning are driven complete, one after another") {
  const sch::LegSpread spread = alike(0);
  const std::vector<sch::ReplayedLeg> legs{{10, 0, &spread.legs[0][0]},
                                           {20, 0, &spread.legs[0][0]}};
  const std::vector<double> allotments{5, 5};
  const sch::PolicyRun run =
      sch::replay_policy(*sched1_policy(), legs, allotments, spread, kProfile, kCost);
  // Complete plans travel at the last budget: 2 s of planning per cell, past
  // the profile's last breakpoint (1 s/cell of travel), times 1.0.
  CHECK(run.begin[0] == 0);
  CHECK(run.end[0] == doctest::Approx(10));
  CHECK(run.begin[1] == doctest::Approx(10));
  CHECK(run.completion == doctest::Approx(30));
  CHECK(run.decisions == 1);  // the end of leg 1's slice decides leg 2
}

TEST_CASE("a search its allotment cuts stops where more planning cannot pay, after monitoring") {
  // 15 s to a complete plan of 10 cells; 10 s allotted, all the profile finds
  // useful: the decision at the cut gives no more, and the leg is driven on
  // its partial plan, 10 expansions per cell: 10 cells x 1 s x 1.1.
  const sch::LegSpread spread = alike(15);
  const std::vector<sch::ReplayedLeg> legs{{10, 15, &spread.legs[0][0]}};
  const std::vector<double> allotments{10};
  for (const double cost : {0.0, 2.0}) {
    CAPTURE(cost);
    const sch::PolicyRun run =
        sch::replay_policy(*sched1_policy(cost), legs, allotments, spread, kProfile, kCost);
    CHECK(run.begin[0] == doctest::Approx(10 + cost));
    CHECK(run.completion == doctest::Approx(10 + cost + 11));
    CHECK(run.decisions == 1);
  }
}

TEST_CASE("a search that completes within its allotment leaves the rest to the next leg") {
  // Leg 1 needs 4 s of its 10, so leg 2's slice starts at 4 s; leg 1's
  // complete plan takes 10 s to drive, and leg 2 (also complete by then,
  // needing 4 s) departs on arrival.
  const sch::LegSpread spread = alike(4);
  const std::vector<sch::ReplayedLeg> legs{{10, 4, &spread.legs[0][0]},
                                           {10, 4, &spread.legs[0][0]}};
  const std::vector<double> allotments{10, 10};
  const sch::PolicyRun run =
      sch::replay_policy(*sched1_policy(), legs, allotments, spread, kProfile, kCost);
  CHECK(run.begin[0] == doctest::Approx(4));
  CHECK(run.begin[1] == doctest::Approx(14));
  CHECK(run.completion == doctest::Approx(24));
}

TEST_CASE("a forecast whose legs cannot vary is its one replay, and the same bytes every time") {
  const sch::LegSpread spread = alike(15);
  const std::vector<double> distances{10, 10, 10};
  const sch::Schedule schedule = sch::sched1(kProfile, distances);
  const auto policy = sched1_policy();
  const std::optional<ClosedLoopForecast> f =
      closed_loop_forecast(*policy, schedule, spread, kProfile, kCost);
  REQUIRE(f);
  std::vector<sch::ReplayedLeg> legs;
  std::vector<double> allotments;
  for (const sch::LegPlan& leg : schedule.legs) {
    legs.push_back({leg.distance, 15 * kCost * leg.distance, &spread.legs[0][0]});
    allotments.push_back(leg.deliberation);
  }
  const sch::PolicyRun run = sch::replay_policy(*policy, legs, allotments, spread, kProfile, kCost);
  CHECK(f->completion == doctest::Approx(run.completion).epsilon(1e-12));
  // The interval is that one completion, rounded outward (quantile.hpp):
  // it holds the replay's completion and is no wider than the rounding.
  CHECK(f->interval[0] <= run.completion);
  CHECK(f->interval[1] >= run.completion);
  CHECK(f->interval[1] - f->interval[0] <= 2.5e-9 * run.completion);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    CHECK(f->begin[i] == doctest::Approx(run.begin[i]).epsilon(1e-12));
    CHECK(f->end[i] == doctest::Approx(run.end[i]).epsilon(1e-12));
  }
  // Not the open-loop schedule's own completion: the loop drives on what it
  // measures (here every leg is cut at its allotment and then stopped).
  const std::optional<ClosedLoopForecast> again =
      closed_loop_forecast(*policy, schedule, spread, kProfile, kCost);
  REQUIRE(again);
  CHECK(again->completion == f->completion);
  CHECK(again->interval == f->interval);
  CHECK(again->end == f->end);
}

TEST_CASE("a leg is forecast from the measured legs of its length, not its class's mean leg") {
  // One class mixing 60 short legs that detour (twice the pooled travel at
  // every budget) with 60 long straight ones; planning is free. A leg of 30
  // cells is one of the long ones: its forecast is the forecast made from the
  // long legs alone, whose travel cannot vary (30 cells x 1 s x 1.0), not one
  // in which half the draws detour like a leg of 2 cells.
  sch::LegSpread mixed, long_only;
  mixed.budgets = long_only.budgets = {0, 5, 10, 20};
  mixed.legs.resize(1);
  long_only.legs.resize(1);
  for (int n = 0; n < 60; ++n) {
    mixed.legs[0].push_back({.complete = 0, .travel = {2, 2, 2, 2}, .distance = 2});
    const sch::LegSpread::Leg straight{
        .complete = 0, .travel = {1.5, 1.2, 1.1, 1.0}, .distance = 30};
    mixed.legs[0].push_back(straight);
    long_only.legs[0].push_back(straight);
  }
  const sch::Schedule schedule = sch::sched1(kProfile, std::vector<double>{30});
  const auto policy = sched1_policy();
  const std::optional<ClosedLoopForecast> f =
      closed_loop_forecast(*policy, schedule, mixed, kProfile, kCost);
  const std::optional<ClosedLoopForecast> reference =
      closed_loop_forecast(*policy, schedule, long_only, kProfile, kCost);
  REQUIRE(f);
  REQUIRE(reference);
  CHECK(reference->completion == doctest::Approx(30));
  CHECK(f->completion == reference->completion);
  CHECK(f->interval == reference->interval);
  // A leg of 2 cells is one of the short ones: 2 cells x 1 s x 2.
  const std::optional<ClosedLoopForecast> short_leg = closed_loop_forecast(
      *policy, sch::sched1(kProfile, std::vector<double>{2}), mixed, kProfile, kCost);
  REQUIRE(short_leg);
  CHECK(short_leg->completion == doctest::Approx(4));
  CHECK(short_leg->interval[1] == doctest::Approx(4));
}

TEST_CASE("no forecast without measured legs or legs") {
  const auto policy = sched1_policy();
  const sch::Schedule schedule = sch::sched1(kProfile, std::vector<double>{10});
  CHECK_FALSE(closed_loop_forecast(*policy, schedule, sch::LegSpread{}, kProfile, kCost));
  CHECK_FALSE(closed_loop_forecast(*policy, sch::Schedule{}, alike(1), kProfile, kCost));
}

}  // namespace courier
