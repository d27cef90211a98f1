// The closed-loop model as a whole (scheduling/closed_loop_model.hpp): each
// answer is the statistic it stands for over the same measured legs and
// profiles (expected_use.hpp, incomplete_profile.hpp, search_outlook.hpp),
// with the fallbacks the closed loop relies on where the legs say nothing,
// and the remaining Pr-I it prices at a state.
#include "scheduling/closed_loop_model.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scheduling/expected_use.hpp"
#include "scheduling/incomplete_profile.hpp"
#include "scheduling/search_outlook.hpp"

namespace courier::scheduling {
namespace {

constexpr double kCost = 0.5;

// Two classes of d (<= 20, > 20), budgets 0, 1, 2, 4 expansions per cell.
// Short legs: 12 complete at 1 and 12 at 3; long legs: 12 each at 2 and 6.
std::shared_ptr<const LegSpread> two_class_spread() {
  auto s = std::make_shared<LegSpread>();
  s->class_bounds = {20};
  s->budgets = {0, 1, 2, 4};
  s->legs.resize(2);
  for (int copy = 0; copy < 12; ++copy) {
    s->legs[0].push_back({1.0, {1.2, 1.0, 1.0, 1.0}, 10});
    s->legs[0].push_back({3.0, {1.6, 1.4, 1.2, 1.0}, 10});
    s->legs[1].push_back({2.0, {1.4, 1.2, 1.0, 1.0}, 30});
    s->legs[1].push_back({6.0, {2.0, 1.8, 1.6, 1.4}, 30});
  }
  return s;
}

// The pooled profile (y = 2 - e/4 per cell at e expansions per cell) and a
// steeper one for the long class.
PathProfile pooled() { return PathProfile::piecewise({{0, 2}, {4 * kCost, 1}}); }
PathProfile long_class() { return PathProfile::piecewise({{0, 2.5}, {1, 1.5}, {4 * kCost, 1.2}}); }

ClosedLoopModel::Inputs inputs(bool expected_use) {
  return {.profile = pooled(),
          .class_bounds = {20},
          .class_profiles = {pooled(), long_class()},
          .spread = two_class_spread(),
          .expansion_cost = kCost,
          .speed = 2,
          .expected_use = expected_use};
}

void check_same(const PathProfile& a, const PathProfile& b) {
  REQUIRE(a.breakpoints().size() == b.breakpoints().size());
  for (std::size_t i = 0; i < a.breakpoints().size(); ++i) {
    CHECK(a.breakpoints()[i].x == b.breakpoints()[i].x);
    CHECK(a.breakpoints()[i].y == b.breakpoints()[i].y);
  }
  CHECK(a.complete_at() == b.complete_at());
}

// E[min(x, need)] over the class's legs, seconds, for a leg of d cells: the
// expected use, computed directly.
double expected_use_of(const LegSpread& s, double d, double x) {
  double sum = 0;
  const std::vector<LegSpread::Leg>& sample = s.legs[s.class_of(d)];
  for (const LegSpread::Leg& leg : sample) sum += std::min(x, leg.complete * kCost * d);
  return sum / static_cast<double>(sample.size());
}

}  // namespace

TEST_CASE("the model's open-leg profiles are the classes', in expected use when it prices so") {
  const ClosedLoopModel by_allotment(inputs(false)), by_use(inputs(true));
  const std::shared_ptr<const LegSpread> spread = two_class_spread();
  const LegSpread& s = *spread;
  CHECK(by_allotment.has_open_profiles());
  CHECK_FALSE(by_allotment.prices_by_use());
  CHECK(by_use.prices_by_use());
  for (const double d : {8.0, 20.0, 21.0, 40.0}) {
    const PathProfile own = d <= 20 ? pooled() : long_class();
    check_same(by_allotment.open_profile(d), own);
    check_same(by_use.open_profile(d), expected_use_profile(s, own, kCost, d));
    // By allotment the allotment is the use; by use it is the inverse of
    // the expected use, which is what the legs then use on average.
    CHECK(by_allotment.allotment_for_use(d, 3) == 3);
    for (const double use : {1.0, 0.3 * d, 0.6 * d}) {
      const double x = by_use.allotment_for_use(d, use);
      CHECK(x == allotment_for_use(s, kCost, d, use));
      CHECK(expected_use_of(s, d, x) == doctest::Approx(use));
    }
  }
}

TEST_CASE("a search still incomplete gets the measured legs' profile, or its own shifted") {
  const ClosedLoopModel model(inputs(false));
  const std::shared_ptr<const LegSpread> spread = two_class_spread();
  const LegSpread& s = *spread;
  // After 1 expansion a cell on a short leg, the 12 legs needing 3 are left
  // (kMinIncomplete): the measured profile of those.
  const std::optional<PathProfile> left = incomplete_profile(s, pooled(), kCost, 10, 5);
  REQUIRE(left);
  check_same(model.incomplete(10, 5), *left);
  // After 3 a cell none is left: the class's profile after that work.
  CHECK_FALSE(incomplete_profile(s, pooled(), kCost, 10, 15));
  check_same(model.incomplete(10, 15), pooled().after(1.5));
  // On a long leg after 50 s (3.3 a cell), the 12 needing 6 are left.
  const std::optional<PathProfile> long_left = incomplete_profile(s, pooled(), kCost, 30, 50);
  REQUIRE(long_left);
  check_same(model.incomplete(30, 50), *long_left);
  // Without measured legs: the same fallback, and no outlook.
  ClosedLoopModel::Inputs bare = inputs(true);
  bare.spread = nullptr;
  const ClosedLoopModel none(bare);
  CHECK_FALSE(none.prices_by_use());
  check_same(none.incomplete(10, 5), pooled().after(0.5));
  check_same(none.incomplete(30, 20), long_class().after(20.0 / 30));
  CHECK_FALSE(none.outlook(10));
}

TEST_CASE("the model's outlook is the measured legs' search outlook") {
  const ClosedLoopModel model(inputs(true));
  for (const double d : {10.0, 30.0}) {
    const SearchOutlook want = search_outlook(*two_class_spread(), pooled(), kCost, d);
    const SearchOutlook* got = model.outlook(d);
    REQUIRE(got != nullptr);
    CHECK(model.outlook(d) == got);  // computed once
    CHECK(got->work == want.work);
    CHECK(got->stop_travel == want.stop_travel);
    CHECK(got->complete_by_next == want.complete_by_next);
    CHECK(got->complete_work == want.complete_work);
    CHECK(got->complete_travel == want.complete_travel);
    CHECK(got->final_work == want.final_work);
  }
}

TEST_CASE("the model's incomplete profiles, kept by how many legs are left, are measured anew") {
  const ClosedLoopModel model(inputs(false));
  const std::shared_ptr<const LegSpread> measured = two_class_spread();
  const LegSpread& spread = *measured;
  // Works that leave the same legs (e0 = 0.5 and 0.7 per cell: all of a
  // class) but differ in the travel at e0, asked in turn, then again.
  for (int pass = 0; pass < 2; ++pass)
    for (const double d : {10.0, 30.0})
      for (const double e0 : {0.5, 0.7, 1.5, 2.5, 1.0, 0.0}) {
        const double work = e0 * kCost * d;
        INFO("d " << d << ", e0 " << e0);
        const std::optional<PathProfile> want =
            incomplete_profile(spread, pooled(), kCost, d, work);
        if (want)
          check_same(model.incomplete(d, work), *want);
        else  // too few legs left: the class's profile shifted by the work
          check_same(model.incomplete(d, work), (d > 20 ? long_class() : pooled()).after(work / d));
      }
}

TEST_CASE("the model's state: a profile per open leg, the work clamped, the search's own profile") {
  const ClosedLoopModel model(inputs(true));
  // 3 planned cells at 2 cells/s and 4 cells unplanned at 2 s a cell.
  CHECK(model.travel(3, 4) == doctest::Approx(1.5 + 8));
  const RunState st = model.state(50, 9.5, {10, 30}, 40, 0);
  CHECK(st.now == 50);
  CHECK(st.robot_busy == 9.5);
  REQUIRE(st.open_profiles.size() == 2);
  check_same(*st.open_profiles[1], model.open_profile(30));
  // 40 s is past the short leg's useful planning: clamped to it.
  CHECK(st.work_done == model.open_profile(10).max_useful_deliberation(10));
  REQUIRE(st.first_profile);
  check_same(*st.first_profile, model.incomplete(10, 40));
  // Nothing under way: no work, no profile of its own; Sched-1 solves it.
  const RunState fresh = model.state(0, 0, {10, 30}, 0);
  CHECK(fresh.work_done == 0);
  CHECK_FALSE(fresh.first_profile);
  CHECK(sched1_from(model.profile(), fresh).legs.size() == 2);
}

TEST_CASE("describe() says how the model prices") {
  const std::string use = ClosedLoopModel(inputs(true)).describe();
  const std::string allotment = ClosedLoopModel(inputs(false)).describe();
  CHECK(use.find("2 cells/s, 0.5 s per expansion") != std::string::npos);
  CHECK(use.find("class 1 (d > 20)") != std::string::npos);
  CHECK(use.find("measured legs: 24 24 per class of d, at 4 budgets") != std::string::npos);
  CHECK(use.find("expected to use") != std::string::npos);
  CHECK(allotment.find("expected to use") == std::string::npos);
}

}  // namespace courier::scheduling
