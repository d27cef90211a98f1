// Baselines, make_schedule by name, the feasibility checker itself, and the
// seed paper's Sched-1 read literally from the OCR.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/baselines.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

const PathProfile kPaper = PathProfile::paper(1.0, 3.0, 0.5, 1.0);  // c = 4
const std::vector<double> kLegs{10, 4, 7};

// Figure 3 of the seed paper as OCR'd, read literally: begin/end are the
// unplanned timeline's, "t = begin(l_j)" (not ":=") is a comparison and does
// nothing, and the result is "Delta + sum T(delta_i)": the robot waits Delta,
// then drives back to back.
Schedule literal_ocr_sched1(const PathProfile& p, const std::vector<double>& legs) {
  const std::size_t k = legs.size();
  const double c = p.slope(0);
  std::vector<double> begin(k), delta(k, 0.0);
  double t = 0;
  for (std::size_t i = 0; i < k; ++i) begin[i] = t, t += p.travel_time(legs[i], 0);
  double gap = 0;
  std::size_t j = k;
  while (j-- > 0) {
    const double cap = p.max_useful_deliberation(legs[j]);
    gap = t > begin[j] ? std::max(c * cap, t - begin[j]) : 0;
    delta[j] = std::min({cap, t - begin[j], (t - begin[j] + gap) / (c + 1)});
    t -= delta[j];
    gap = std::max(0.0, gap - c * delta[j]);
    if (t == begin[0] || j == 0) break;
  }
  double wait = 0;
  if (c > 1 && gap > 0) {
    wait = std::min(p.max_useful_deliberation(legs[j]) - delta[j], gap / c);
    delta[j] += wait;
    for (std::size_t i = 0; i < j; ++i) delta[i] = 0;
  }
  Schedule s;
  s.scheduler = SchedulerId::pr1;  // the OCR reading of Sched-1, a pr1 schedule
  double robot = wait, processor = 0;
  for (std::size_t i = 0; i < k; ++i) {
    if (delta[i] > 0) s.processor.push_back({SliceKind::path, i, processor, processor + delta[i]});
    processor += delta[i];
    LegPlan leg;
    leg.distance = legs[i];
    leg.deliberation = delta[i];
    leg.begin = robot;
    leg.end = robot + p.travel_time(legs[i], delta[i]);
    robot = leg.end;
    s.legs.push_back(leg);
  }
  s.predicted_completion = robot;
  return s;
}

}  // namespace

TEST_CASE(
    "the seed's Sched-1 read literally promises 21 for docs/model.md's example, below the optimum "
    "26, "
    "with an infeasible schedule") {
  const Schedule ocr = literal_ocr_sched1(kPaper, kLegs);
  CHECK(ocr.predicted_completion == doctest::Approx(21.0));
  const auto problem = check_feasible(ocr, kPaper);
  REQUIRE(problem.has_value());
  CHECK(problem->find("after the leg begins") != std::string::npos);  // leg 1 unplanned at t = 0
  CHECK(sched1(kPaper, kLegs).predicted_completion == doctest::Approx(26.0));
}

TEST_CASE("baselines: none, plan-first and greedy have their closed forms") {
  // none: 3 (10 + 4 + 7); plan-first: wait 10.5 then 21; greedy: (5+10) + (2+4) + (3.5+7).
  CHECK(schedule_none(kPaper, kLegs).predicted_completion == doctest::Approx(63.0));
  CHECK(schedule_plan_first(kPaper, kLegs).predicted_completion == doctest::Approx(31.5));
  CHECK(schedule_greedy(kPaper, kLegs).predicted_completion == doctest::Approx(31.5));
  const Schedule pf = schedule_plan_first(kPaper, kLegs);
  CHECK(pf.legs[0].begin == doctest::Approx(10.5));
  const Schedule g = schedule_greedy(kPaper, kLegs);
  CHECK(g.legs[1].begin == doctest::Approx(15 + 2));
  CHECK(g.processor[1].start == doctest::Approx(15));
}

TEST_CASE("plan-first and greedy are predicted with the mean cost of a complete plan") {
  // The curve reaches its floor at x = 10 s/cell (where the slowest legs
  // finish); a complete plan costs 2 s/cell on average.
  const PathProfile curve = PathProfile::piecewise({{0, 3.0}, {1, 1.5}, {10, 1.0}});
  CHECK(curve.complete_at() == 10);  // default: the last breakpoint
  CHECK_FALSE(curve.has_complete_at());
  const PathProfile p = curve.with_complete_at(2.0);
  CHECK(p.complete_at() == 2.0);
  CHECK(p.breakpoints().size() == curve.breakpoints().size());
  CHECK_THROWS_AS(curve.with_complete_at(-1), std::invalid_argument);
  CHECK_THROWS_AS(curve.with_complete_at(INFINITY), std::invalid_argument);
  const std::vector<double> legs{10, 20};
  // plan-first: wait 2 * 30 = 60, then travel 10 * 1.0 and 20 * 1.0.
  const Schedule first = schedule_plan_first(p, legs);
  CHECK(first.legs[0].until_complete);
  CHECK(first.legs[0].deliberation == doctest::Approx(20));
  CHECK(first.legs[0].begin == doctest::Approx(60));
  CHECK(first.predicted_completion == doctest::Approx(90));
  CHECK(check_feasible(first, p) == std::nullopt);
  // greedy: plan 20, drive 10, plan 40, drive 20.
  const Schedule greedy = schedule_greedy(p, legs);
  CHECK(greedy.legs[1].begin == doctest::Approx(70));
  CHECK(greedy.predicted_completion == doctest::Approx(90));
  CHECK(check_feasible(greedy, p) == std::nullopt);
  // The checker holds such legs to the expected cost and the floor's travel.
  Schedule bad = first;
  bad.legs[0].deliberation = 5;
  CHECK(check_feasible(bad, p).has_value());
  bad = first;
  bad.legs[1].end += 1;
  bad.predicted_completion += 1;
  CHECK(check_feasible(bad, p).has_value());
  // Sched-1 does not use complete_at: the fixed-deliberation curve is its model.
  CHECK(sched1(p, legs).predicted_completion ==
        doctest::Approx(sched1(curve, legs).predicted_completion));
}

TEST_CASE("Sched-1 is never worse than a baseline, and every output is feasible") {
  Draw draw(0x55);
  for (int n = 0; n < (testing::sanitized() ? 100 : 1000); ++n) {
    const PathProfile p = draw.uniform() < 0.5 ? testing::random_paper_profile(draw)
                                               : testing::random_convex_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 30);
    const Schedule best = sched1(p, legs);
    for (const Schedule& s :
         {best, schedule_none(p, legs), schedule_plan_first(p, legs), schedule_greedy(p, legs)}) {
      const auto problem = check_feasible(s, p);
      INFO(s.scheduler << ": " << problem.value_or(""));
      REQUIRE_FALSE(problem.has_value());
      CHECK(best.predicted_completion <= s.predicted_completion * (1 + 1e-12));
    }
  }
}

TEST_CASE("make_schedule dispatches by name and refuses unknown names and a missing tour profile") {
  const std::optional<TourProfile> tour = TourProfile(15.0, 0.29, 0.2);
  for (const SchedulerTraits& row : schedulers()) {
    const std::string_view name = row.name;
    const Schedule s = make_schedule(name, kPaper, kLegs, tour);
    CHECK(s.scheduler == row.id);
    CHECK(traits(s.scheduler).name == name);
    CHECK_FALSE(check_feasible(s, kPaper).has_value());
  }
  CHECK(make_schedule("pr1", kPaper, kLegs, std::nullopt).predicted_completion ==
        doctest::Approx(26.0));
  CHECK_THROWS_WITH_AS(make_schedule("pr2", kPaper, kLegs, std::nullopt),
                       "scheduler pr2 needs a tour profile (tour_profile)", std::invalid_argument);
  CHECK_THROWS_WITH_AS(make_schedule("pr3", kPaper, kLegs, std::nullopt),
                       "scheduler pr3 needs a tour profile (tour_profile)", std::invalid_argument);
  // The message lists the table (a row added later is listed too).
  const std::string known = scheduler_list();
  CHECK(known.rfind("none, plan-first, greedy, pr1, pr2, pr3, pr1-cl, pr2-cl, pr3-cl, pr1-dp", 0) ==
        0);
  CHECK_THROWS_WITH_AS(make_schedule("sched9", kPaper, kLegs, tour),
                       ("unknown scheduler 'sched9' (known: " + known + ")").c_str(),
                       std::invalid_argument);
  CHECK_THROWS_AS(make_schedule("pr1", kPaper, std::vector<double>{}, tour), std::invalid_argument);
  CHECK_THROWS_WITH_AS(make_schedule("pr1", kPaper, std::vector<double>{3, -1}, tour),
                       "legs[1]: must be a finite distance >= 0", std::invalid_argument);
}

TEST_CASE("check_feasible catches each kind of violation") {
  const Schedule good = sched1(kPaper, kLegs);
  REQUIRE_FALSE(check_feasible(good, kPaper).has_value());
  auto broken = [&](auto&& mutate) {
    Schedule s = good;
    mutate(s);
    return check_feasible(s, kPaper).value_or("");
  };
  CHECK(broken([](Schedule& s) { s.legs[0].deliberation = 6; }).find("outside") !=
        std::string::npos);
  CHECK(broken([](Schedule& s) {
          s.legs[1].begin -= 1;
          s.legs[1].end -= 1;
        }).find("before the previous leg ends") != std::string::npos);
  CHECK(broken([](Schedule& s) { s.legs[2].end += 1; }).find("the profile says") !=
        std::string::npos);
  CHECK(broken([](Schedule& s) { s.processor[1].start -= 1; }).find("overlaps") !=
        std::string::npos);
  CHECK(broken([](Schedule& s) {
          s.legs[0].begin = 4;
          s.legs[0].end = 14;
        }).find("after the leg begins") != std::string::npos);
  CHECK(broken([](Schedule& s) { s.processor.pop_back(); }).find("processor slices give") !=
        std::string::npos);
  CHECK(broken([](Schedule& s) { s.predicted_completion = 25; }).find("predicted completion") !=
        std::string::npos);
  CHECK(broken([](Schedule& s) {
          s.legs[0].segment_deliberation[0] = 1;
        }).find("segment parts sum") != std::string::npos);
  CHECK(broken([](Schedule& s) {
          s.processor.push_back({SliceKind::tour, 0, 10.5, 11});
          s.tour_improvement = 0.5;
          s.legs[2].expected = true;
        }).find("plans improved-tour leg") != std::string::npos);
  Schedule unplanned = schedule_none(kPaper, kLegs);  // legs begin at 0, 30, 42
  unplanned.processor.push_back({SliceKind::tour, 0, 0, 35});
  unplanned.tour_improvement = 35;
  unplanned.legs[1].expected = unplanned.legs[2].expected = true;
  CHECK(check_feasible(unplanned, kPaper).value_or("").find("after the improved tour starts") !=
        std::string::npos);
}

}  // namespace courier::scheduling

namespace courier::scheduling {

TEST_CASE(
    "every scheduler is feasible on one leg, zero legs and a profile where planning never "
    "helps") {
  const std::optional<TourProfile> tour = TourProfile(5.0, 0.29, 0.2);
  const PathProfile profiles[] = {kPaper, PathProfile::paper(2, 2, 0.5, 1),
                                  PathProfile::piecewise({{0, 3}, {0.2, 1.5}, {1, 1}})};
  const std::vector<double> cases[] = {{7}, {0}, {0, 0, 3}, {12, 0, 5, 9}};
  for (const PathProfile& p : profiles)
    for (const std::vector<double>& legs : cases)
      for (const SchedulerTraits& row : schedulers()) {
        const std::string_view name = row.name;
        const Schedule s = make_schedule(name, p, legs, tour);
        const auto problem = check_feasible(s, p);
        INFO(name << ": " << problem.value_or(""));
        CHECK_FALSE(problem.has_value());
        CHECK(s.legs.size() == legs.size());
      }
  // Planning never helps: every scheduler that may skip it drives straight away.
  const PathProfile flat = PathProfile::paper(2, 2, 0.5, 1);
  CHECK(make_schedule("pr1", flat, kLegs, tour).predicted_completion == doctest::Approx(42.0));
}

}  // namespace courier::scheduling
