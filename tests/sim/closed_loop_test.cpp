// The closed-loop reschedulers on states and outlooks where the right
// decision is known (sim/closed_loop.hpp): the robot's remaining travel is
// priced as the ahead list says, and the monitors stop or go on as the
// search's outlook dictates, the DP looking past an increment that buys
// nothing where the myopic rule cannot.
#include "sim/closed_loop.hpp"

#include <doctest/doctest.h>

#include <memory>
#include <optional>
#include <utility>

namespace courier {
namespace {

namespace sch = courier::scheduling;

// Planning a leg buys 1 s of travel per s up to 1 s/cell: y(0) = 3, y(1) = 2.
const sch::PathProfile kProfile = sch::PathProfile::piecewise({{0.0, 3.0}, {1.0, 2.0}});

// One open leg of 10 cells, its search under way with `work` seconds done,
// the robot standing at its start (every second of planning is a second of
// waiting).
DecisionPoint waiting_for(double work) {
  DecisionPoint p;
  p.now = 100;
  p.first_open = 3;
  p.work_done = work;
  p.open_distances = {10};
  return p;
}

// An outlook with monitoring points at 0, 10, 20 s of work: a search
// incomplete at 0 never completes by 10, but one incomplete at 10 surely
// completes by 20 (after 2 s more), with a far shorter path. One still
// incomplete at 20 runs on to completion (chance 1) at 45 s of work, as the
// measured searches that got there did, and no faster for it.
sch::SearchOutlook two_step() {
  sch::SearchOutlook o;
  o.work = {0, 10, 20};
  o.stop_travel = {60, 60, 60};
  o.complete_by_next = {0, 1, 1};
  o.complete_work = {0, 12, 45};
  o.complete_travel = {60, 20, 60};
  o.final_work = 50;
  return o;
}

// The horizon with legs still incomplete at the last point, planning cheap:
// from 20 s of work they complete after 5 s more on average, with a path
// taking 20 s instead of the 60 s of stopping.
sch::SearchOutlook cheap_last_interval() {
  sch::SearchOutlook o = two_step();
  o.complete_work = {0, 12, 25};
  o.complete_travel = {60, 20, 20};
  o.final_work = 40;
  return o;
}

// The model of kProfile alone, at 1 cell/s: no classes, no measured legs.
std::shared_ptr<const sch::ClosedLoopModel> profile_model() {
  return std::make_shared<const sch::ClosedLoopModel>(
      sch::ClosedLoopModel::Inputs{.profile = kProfile, .speed = 1.0});
}

// A monitor's decision for a search with outlook `o` and `work` seconds done.
Decision monitored(const sch::SearchOutlook& o, sch::Monitor m, double work, double cost = 0) {
  return monitored_decision(*profile_model(), waiting_for(work), o,
                            {.monitor = m, .monitoring_cost = cost});
}

}  // namespace

TEST_CASE("the robot's remaining travel is its planned cells at speed plus the rest unplanned") {
  DecisionPoint p;
  p.now = 5;
  p.ahead = {{4, 2}, {10, 0}};  // 4 planned cells then 2 unplanned; a complete path of 10
  p.open_distances = {7};
  const sch::RunState s = run_state(kProfile, 2.0, p);
  CHECK(s.robot_busy == doctest::Approx(4 / 2.0 + 2 * 3.0 + 10 / 2.0));
  CHECK(s.open == std::vector<double>{7});
  CHECK(s.work_done == 0);
}

TEST_CASE("the DP monitor plans through an increment that buys nothing; the myopic rule stops") {
  const sch::Monitor dp = sch::Monitor::dp, myopic = sch::Monitor::myopic;
  // At work 0: stopping now ends at 100 + 60 = 160. Going on to 10 and
  // stopping there ends at 170 (myopic: stop); going on to the sure
  // completion ends at 100 + 12 + 20 = 132 (DP: go on, to the next point).
  const Decision a = monitored(two_step(), dp, 0);
  REQUIRE(a.allotments.size() == 1);
  CHECK(a.allotments[0] == 10);
  CHECK(a.predicted_completion == doctest::Approx(132));
  const Decision b = monitored(two_step(), myopic, 0);
  CHECK(b.allotments[0] == 0);
  CHECK(b.predicted_completion == doctest::Approx(160));
  // At work 10 both see the sure completion one step ahead and go on.
  CHECK(monitored(two_step(), dp, 10).allotments[0] == 20);
  CHECK(monitored(two_step(), myopic, 10).allotments[0] == 20);
  // At the last point going on to completion buys nothing here (45 s more
  // work for the same travel): stop where it stands.
  CHECK(monitored(two_step(), dp, 20).allotments[0] == 20);
  CHECK(monitored(two_step(), myopic, 20).allotments[0] == 20);
}

TEST_CASE("the horizon is never absorbing: at the last point a search worth finishing goes on") {
  for (const sch::Monitor m : {sch::Monitor::dp, sch::Monitor::myopic}) {
    // Stopping at 20 ends at 100 + 60 = 160; finishing ends at 100 + 5 + 20
    // = 125: the monitor allots on, to where every measured search was done.
    const Decision d = monitored(cheap_last_interval(), m, 20);
    CHECK(d.allotments[0] == 40);
    CHECK(d.predicted_completion == doctest::Approx(125));
    // A search past even that goes on by another stretch of the same length.
    CHECK(monitored(cheap_last_interval(), m, 41).allotments[0] == doctest::Approx(61));
  }
  // From work 0 the DP values the chain with the last interval finished:
  // going on is worth 132 (done by 20 surely after 10 more), as before.
  CHECK(monitored(cheap_last_interval(), sch::Monitor::dp, 0).predicted_completion ==
        doctest::Approx(132));
}

TEST_CASE("a decision between monitoring points prices the time from the work done") {
  // 5 s of work done, half way from point 0 to point 10: reaching 10 takes 5
  // s more, not 10, and the sure completion after it ends at 100 + 5 + 2 + 20.
  const Decision dp = monitored(two_step(), sch::Monitor::dp, 5);
  CHECK(dp.allotments[0] == 10);
  CHECK(dp.predicted_completion == doctest::Approx(127));
  // The myopic rule sees stopping at 10 (105 + 60) against stopping now (160).
  const Decision myopic = monitored(two_step(), sch::Monitor::myopic, 5);
  CHECK(myopic.allotments[0] == 5);
  CHECK(myopic.predicted_completion == doctest::Approx(160));
}

TEST_CASE("the monitoring cost is charged where the execution charges it") {
  // The execution charges a monitoring point's cost when the search reaches
  // it incomplete (sim/execution.cpp, the slice end that reschedules with
  // the cost), whatever is decided there, and nothing when a search
  // completes. From work 0, at 1 s a point: point 10 is reached at 100 + 10
  // + 1, and the completion 2 s later is charged nothing: 111 + 2 + 20.
  CHECK(monitored(two_step(), sch::Monitor::dp, 0, 1).predicted_completion == doctest::Approx(133));
  // When this decision is itself a monitoring point, its cost comes first.
  DecisionPoint at_point = waiting_for(0);
  at_point.monitoring = 1;
  const Decision d = monitored_decision(*profile_model(), at_point, two_step(),
                                        {.monitor = sch::Monitor::dp, .monitoring_cost = 1});
  CHECK(d.allotments[0] == 10);
  CHECK(d.predicted_completion == doctest::Approx(134));
}

TEST_CASE("a monitoring cost can make going on not worth it") {
  // Each monitoring point costs 30 s: the DP's two steps cost 60 s of waiting,
  // more than the 28 s they would save.
  CHECK(monitored(two_step(), sch::Monitor::dp, 0, 30).allotments[0] == 0);
}

TEST_CASE("without an outlook the monitored rescheduler is the closed loop's") {
  // No measured legs: the model has no outlook to monitor by.
  const ClosedLoopRescheduler monitor(profile_model(), {.monitor = sch::Monitor::dp});
  const Rescheduler closed = sched1_rescheduler(kProfile, 1.0);
  for (double work : {0.0, 3.0}) {
    const Decision m = monitor(waiting_for(work)), c = closed(waiting_for(work));
    CHECK(m.allotments == c.allotments);
    CHECK(m.predicted_completion == c.predicted_completion);
  }
}

}  // namespace courier
