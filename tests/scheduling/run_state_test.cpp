// Closed-loop rescheduling's core (scheduling/run_state.hpp): Sched-1 solved
// again from the middle of a run. When the state is the one the schedule
// predicted, re-solving must reproduce the rest of that schedule (Bellman);
// every intermediate schedule is feasible; and the first leg's work done is
// priced exactly (against a brute-force minimisation over its extra time).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/sched1.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

int instances(int n) { return testing::sanitized() ? n / 10 : n; }

// The state at time t that `s` predicts: the first leg whose planning is not
// over by t, the work it has had, and the robot's travel until it stands at
// that leg's start (the legs before it are all planned by then).
RunState predicted_state(const Schedule& s, const std::vector<double>& legs, double t) {
  RunState state;
  state.now = t;
  double processor = 0;
  std::size_t first = 0;
  for (; first < legs.size(); ++first) {
    const double end = processor + s.legs[first].deliberation;
    if (end > t) break;  // this leg's planning is under way at t, or later
    processor = end;
  }
  state.work_done = first < legs.size() ? std::max(0.0, t - processor) : 0.0;
  const double ready = first == 0 ? 0.0 : s.legs[first - 1].end;
  state.robot_busy = std::max(0.0, ready - t);
  state.open.assign(legs.begin() + static_cast<std::ptrdiff_t>(first), legs.end());
  return state;
}

// check_feasible for the rest re-solved from `state`: the leg under way is
// checked against the profile shifted by its work done.
std::optional<std::string> rest_problem(const Schedule& rest, const PathProfile& profile,
                                        const RunState& state) {
  const PathProfile first = state.open[0] > 0 && state.work_done > 0
                                ? profile.after(state.work_done / state.open[0])
                                : profile;
  return check_feasible(rest, profile, first);
}

}  // namespace

TEST_CASE("re-solving from the predicted state reproduces the rest of the schedule") {
  Draw draw(0xbe11);
  int checked = 0;
  for (int n = 0; n < instances(400); ++n) {
    const PathProfile profile =
        n % 2 == 0 ? testing::random_convex_profile(draw) : testing::random_paper_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 30);
    const Schedule s = sched1(profile, legs);
    // Decision points: each end of a planning slice, each predicted arrival,
    // and a few instants in between (a slice cut mid-way).
    std::vector<double> times;
    for (const Slice& slice : s.processor) times.push_back(slice.end);
    for (const LegPlan& leg : s.legs) times.push_back(leg.end);
    for (int r = 0; r < 5; ++r) times.push_back(draw.uniform(0, s.predicted_completion));
    for (double t : times) {
      const RunState state = predicted_state(s, legs, t);
      const Schedule rest = sched1_from(profile, state);
      INFO("instance " << n << ", t = " << t << ", " << state.open.size() << " open legs");
      CHECK(sched1_completion(profile, state) == rest.predicted_completion);
      if (!rest.legs.empty()) {
        const auto problem = rest_problem(rest, profile, state);
        INFO(problem.value_or(""));
        REQUIRE_FALSE(problem.has_value());
      }
      const double scale = std::max(1.0, s.predicted_completion);
      CHECK(std::abs(rest.predicted_completion - s.predicted_completion) <= 1e-9 * scale);
      const std::size_t first = legs.size() - state.open.size();
      for (std::size_t i = 0; i < state.open.size(); ++i) {
        const double total = rest.legs[i].deliberation + (i == 0 ? state.work_done : 0.0);
        CHECK(std::abs(total - s.legs[first + i].deliberation) <= 1e-9 * scale);
      }
      ++checked;
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("with a profile per leg, re-solving from the predicted state reproduces the rest too") {
  // pr1 plans each leg with its class's profile (conditioned on d) and pr1-cl
  // re-solves with the open legs' own profiles: Bellman must still hold.
  Draw draw(0x7e7e);
  int checked = 0;
  for (int n = 0; n < instances(200); ++n) {
    const std::vector<double> legs = testing::random_legs(draw, 20);
    std::vector<PathProfile> profiles;
    for (std::size_t i = 0; i < legs.size(); ++i)
      profiles.push_back(i % 3 == 0 ? testing::random_paper_profile(draw)
                                    : testing::random_convex_profile(draw));
    const Schedule s = sched1(profiles, legs);
    std::vector<double> times;
    for (const Slice& slice : s.processor) times.push_back(slice.end);
    for (const LegPlan& leg : s.legs) times.push_back(leg.end);
    for (int r = 0; r < 3; ++r) times.push_back(draw.uniform(0, s.predicted_completion));
    for (double t : times) {
      RunState state = predicted_state(s, legs, t);
      const std::size_t first = legs.size() - state.open.size();
      for (std::size_t i = first; i < profiles.size(); ++i)
        state.open_profiles.push_back(&profiles[i]);
      // `profile` is not used for the open legs: pass one that differs.
      const PathProfile other = testing::random_convex_profile(draw);
      const Schedule rest = sched1_from(other, state);
      INFO("instance " << n << ", t = " << t << ", " << state.open.size() << " open legs");
      // The completion alone is the schedule's, to the bit.
      CHECK(sched1_completion(other, state) == rest.predicted_completion);
      if (!rest.legs.empty()) {
        std::vector<PathProfile> own(profiles.begin() + static_cast<std::ptrdiff_t>(first),
                                     profiles.end());
        if (state.open[0] > 0 && state.work_done > 0)
          own[0] = own[0].after(state.work_done / state.open[0]);
        const auto problem = check_feasible(rest, std::span<const PathProfile>(own));
        INFO(problem.value_or(""));
        REQUIRE_FALSE(problem.has_value());
      }
      const double scale = std::max(1.0, s.predicted_completion);
      CHECK(std::abs(rest.predicted_completion - s.predicted_completion) <= 1e-9 * scale);
      for (std::size_t i = 0; i < state.open.size(); ++i) {
        const double total = rest.legs[i].deliberation + (i == 0 ? state.work_done : 0.0);
        CHECK(std::abs(total - s.legs[first + i].deliberation) <= 1e-9 * scale);
      }
      ++checked;
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("a real state differs from the prediction: the re-solved schedule is optimal from it") {
  // One open leg partly planned: the rest is a one-variable problem,
  // piecewise linear in the extra planning, so its minimum over a grid plus
  // every kink (the profile's breakpoints, the robot's arrival) is an
  // independent reference.
  Draw draw(0x0de1);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile profile = testing::random_convex_profile(draw);
    RunState state;
    state.robot_busy = draw.uniform() < 0.3 ? 0.0 : draw.uniform(0, 40);
    const double d = draw.uniform(1, 60);
    state.open = {d};
    state.work_done = draw.uniform(0, 1) * profile.max_useful_deliberation(d);
    state.now = state.work_done + draw.uniform(0, 50);
    const Schedule rest = sched1_from(profile, state);
    const auto problem = check_feasible(rest, profile, profile.after(state.work_done / d));
    INFO(problem.value_or(""));
    REQUIRE_FALSE(problem.has_value());
    double best = INFINITY;
    const double room = profile.max_useful_deliberation(d) - state.work_done;
    std::vector<double> candidates{state.robot_busy};
    for (const Breakpoint& p : profile.breakpoints())
      candidates.push_back(p.x * d - state.work_done);
    for (int g = 0; g <= 2000; ++g) candidates.push_back(room * g / 2000.0);
    for (double more : candidates) {
      if (!(more >= 0 && more <= room)) continue;
      const double end = std::max(state.now + state.robot_busy, state.now + more) +
                         profile.travel_time(d, state.work_done + more);
      best = std::min(best, end);
    }
    INFO("instance " << n);
    CHECK(std::abs(rest.predicted_completion - best) <= 1e-9 * best);
  }
}

TEST_CASE("in a Pr-III prefix, re-solving with its window reproduces the prefix's plan") {
  Draw draw(0x9e3f);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile profile =
        n % 2 == 0 ? testing::random_convex_profile(draw) : testing::random_paper_profile(draw);
    std::vector<double> prefix = testing::random_legs(draw, 6);
    const double window = draw.uniform(0, 200);
    // Pr-III's own prefix decision (pr3.cpp) and its value max(E, Delta + w).
    const std::vector<double> delta = detail::sched1_deliberation(profile, prefix, window);
    double arrival = 0, planning = 0;
    for (std::size_t l = 0; l < prefix.size(); ++l) {
      planning += delta[l];
      arrival = std::max(arrival, planning) + profile.travel_time(prefix[l], delta[l]);
    }
    const double value = std::max(arrival, planning + window);
    RunState start;
    start.open = prefix;
    start.window = window;
    const Schedule s = sched1_from(profile, start);
    INFO("instance " << n << ", window " << window);
    CHECK(sched1_completion(profile, start) == s.predicted_completion);
    const double scale = std::max(1.0, value);
    CHECK(std::abs(s.predicted_completion - value) <= 1e-9 * scale);
    CHECK(std::abs(s.tour_improvement - window) <= 1e-12 * scale);
    for (std::size_t i = 0; i < prefix.size(); ++i)
      CHECK(std::abs(s.legs[i].deliberation - delta[i]) <= 1e-9 * scale);
    // Feasible, and when the robot waits for the improvement the end is its end.
    CHECK_FALSE(check_feasible(s, profile).has_value());
    if (value > s.legs.back().end * (1 + 1e-6) + 1e-6) {
      Schedule robot_end = s;
      robot_end.predicted_completion = s.legs.back().end;
      CHECK(check_feasible(robot_end, profile).has_value());
    }
    // From the predicted state at each slice end and arrival: the same rest.
    std::vector<double> times;
    for (const Slice& slice : s.processor)
      if (slice.kind == SliceKind::path) times.push_back(slice.end);
    for (const LegPlan& leg : s.legs) times.push_back(leg.end);
    for (double t : times) {
      RunState state = predicted_state(s, prefix, t);
      if (state.open.empty()) continue;
      state.window = window;
      const Schedule rest = sched1_from(profile, state);
      INFO("t = " << t);
      CHECK(sched1_completion(profile, state) == rest.predicted_completion);
      const auto problem = rest_problem(rest, profile, state);
      INFO(problem.value_or(""));
      CHECK_FALSE(problem.has_value());
      CHECK(std::abs(rest.predicted_completion - value) <= 1e-9 * scale);
      const std::size_t first = prefix.size() - state.open.size();
      for (std::size_t i = 0; i < state.open.size(); ++i) {
        const double total = rest.legs[i].deliberation + (i == 0 ? state.work_done : 0.0);
        CHECK(std::abs(total - delta[first + i]) <= 1e-9 * scale);
      }
    }
  }
}

TEST_CASE(
    "a rest solved once predicts, at any time and travel, what sched1_from does, to the bit") {
  Draw draw(0x2e57c0);
  for (int n = 0; n < instances(200); ++n) {
    const PathProfile profile = testing::random_convex_profile(draw);
    RunState state;
    state.open = testing::random_legs(draw, 12);
    if (n % 3 == 0) state.open.clear();  // nothing open: the robot's travel alone
    if (n % 4 == 1) state.window = draw.uniform(0, 100);
    std::vector<PathProfile> own;
    for (std::size_t i = 0; i < state.open.size() && n % 2 == 0; ++i)
      own.push_back(i % 3 == 0 ? testing::random_paper_profile(draw)
                               : testing::random_convex_profile(draw));
    for (const PathProfile& p : own) state.open_profiles.push_back(&p);
    const RestCompletion rest(profile, state);
    for (int r = 0; r < 4; ++r) {
      RunState at = state;
      at.now = draw.uniform(0, 500);
      at.robot_busy = r == 0 ? 0.0 : draw.uniform(0, 200);
      INFO("instance " << n << ", now " << at.now << ", robot busy " << at.robot_busy);
      CHECK(rest.at(at.now, at.robot_busy) == sched1_from(profile, at).predicted_completion);
    }
  }
}

TEST_CASE("a run state with nothing open predicts the robot's remaining travel") {
  const PathProfile profile = PathProfile::paper(1, 3, 0.5, 1);
  RunState state;
  state.now = 10;
  state.robot_busy = 7.5;
  const Schedule rest = sched1_from(profile, state);
  CHECK(rest.legs.empty());
  CHECK(rest.predicted_completion == 17.5);
  CHECK(sched1_completion(profile, state) == 17.5);
  state.open = {4};
  state.work_done = 3;  // beyond the leg's useful 2 s
  CHECK_THROWS_AS(sched1_from(profile, state), std::invalid_argument);
  CHECK_THROWS_AS(sched1_completion(profile, state), std::invalid_argument);
  state.work_done = -1;
  CHECK_THROWS_AS(sched1_from(profile, state), std::invalid_argument);
  CHECK_THROWS_AS(sched1_completion(profile, state), std::invalid_argument);
  state.work_done = 1;
  state.now = 0.5;  // more work than time
  CHECK_THROWS_AS(sched1_from(profile, state), std::invalid_argument);
  CHECK_THROWS_AS(sched1_completion(profile, state), std::invalid_argument);
}

}  // namespace courier::scheduling
