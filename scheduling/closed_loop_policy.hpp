// ClosedLoopPolicy: what a closed loop (pr1-cl, pr2-cl, pr3-cl, pr1-dp,
// pr1-voc) decides at a decision point of its run, from the prices of its
// ClosedLoopModel (closed_loop_model.hpp).
//
// At every decision point (an arrival, the end of a planning slice) the
// remaining Pr-I is solved again (run_state.hpp) from what the run knows:
// the time, the robot's remaining travel, the work the search under way has
// done, and the open legs. Sched-1's allotments are the decision, or a
// monitor of the search under way overrides the first (go on to the next
// monitoring point of its outlook, or stop). The point is model-only, so the
// same decisions are taken by the execution (sim/closed_loop.hpp builds the
// point from the simulated run) and by the forecast that simulates the
// policy on drawn legs (closed_loop_forecast.hpp), never by a copy.
#pragma once

#include <memory>
#include <vector>

#include "scheduling/closed_loop_model.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/scheduler.hpp"
#include "scheduling/search_outlook.hpp"

namespace courier::scheduling {

// What a closed-loop run knows at one decision point, in the model's terms.
struct ClosedLoopPoint {
  double now = 0;
  double robot_busy = 0;     // seconds before the robot stands at the first open leg's start
  std::vector<double> open;  // Manhattan d of the open legs, in tour order
  double work_done = 0;      // seconds the first open leg's search under way has had, else 0
  bool given_order = false;  // the open legs keep the given order (a Pr-III prefix)
  double window = 0;         // Pr-III before its improvement: the plan's window and rest
  double rest = 0;           // (sim/decision_point.hpp)
  double monitoring = 0;     // processor seconds this decision costs the search under way
};

// Per open leg its total deliberation (work done included), and the
// completion the decision predicts.
struct ClosedLoopDecision {
  std::vector<double> allotments;
  double predicted_completion = 0;
};

// none: Sched-1's allotments. dp, myopic: the search under way is
// monitored: at each monitoring point of its outlook it goes on to the next
// one or stops, comparing the completion the re-solved rest of the schedule
// predicts either way. `dp`: the optimal stopping rule over the whole
// outlook (a backward recursion); `myopic`: go on while one more increment,
// then stopping, beats stopping now. Other legs keep Sched-1's allotments.
struct MonitorRule {
  Monitor monitor = Monitor::none;
  double monitoring_cost = 0;  // processor seconds per monitoring point
};

// The remaining Pr-I at `point`, priced by `model`.
RunState run_state(const ClosedLoopModel& model, const ClosedLoopPoint& point);

// The monitor's decision at `point` for a search with `outlook`: Sched-1's
// for the other legs, the search under way's allotment (its work done: stop;
// the next monitoring point's work, or on to completion from the last) and
// the completion predicted. `rule.monitor` is dp or myopic.
ClosedLoopDecision monitored_decision(const ClosedLoopModel& model, const ClosedLoopPoint& point,
                                      const SearchOutlook& outlook, const MonitorRule& rule);

// `own` prices the open legs, `given_order` (when set) the legs that keep
// the given order while `own`'s are the improved tour's (a Pr-III prefix of
// pr2-cl and pr3-cl). Where the model prices by expected use, each leg not
// begun yet is given the allotment under which it is expected to use what
// was set aside for it (the search under way too when Sched-1 decides and it
// has not begun; a monitor decides it in work itself).
class ClosedLoopPolicy {
 public:
  ClosedLoopPolicy(std::shared_ptr<const ClosedLoopModel> own, MonitorRule rule,
                   std::shared_ptr<const ClosedLoopModel> given_order = nullptr);
  // The model that prices a point's open legs.
  const ClosedLoopModel& model(bool given_order) const {
    return given_order && given_order_ ? *given_order_ : *own_;
  }
  const MonitorRule& rule() const { return rule_; }
  // `first_only`: only the first open leg's allotment is final (a replay
  // starts only that slice before the next decision); the others are left
  // Sched-1's, without the inverse of expected use.
  ClosedLoopDecision decide(const ClosedLoopPoint& point, bool first_only = false) const;

 private:
  std::shared_ptr<const ClosedLoopModel> own_, given_order_;
  MonitorRule rule_;
};

}  // namespace courier::scheduling
