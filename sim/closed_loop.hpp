// The closed loop's rescheduler (pr1-cl, pr2-cl, pr3-cl, pr1-dp, pr1-voc):
// at every decision point of a run (sim/execution.hpp's DecisionPoint) the
// remaining Pr-I is solved again (scheduling/run_state.hpp) from what the run
// knows: the time, the robot's remaining travel (planned cells at the speed,
// the rest at the profile's unplanned cost per cell), the work the search
// under way has done, and the open legs. Finished legs and planned paths stay.
// How each is priced is the model's (scheduling/closed_loop_model.hpp); what
// is decided from the price is the policy's: Sched-1's allotments, or a
// monitor of the search under way.
#pragma once

#include <memory>

#include "scheduling/closed_loop_model.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/scheduler.hpp"
#include "scheduling/search_outlook.hpp"
#include "sim/execution.hpp"

namespace courier {

// The remaining problem at `point`, priced by `model`.
scheduling::RunState run_state(const scheduling::ClosedLoopModel& model,
                               const DecisionPoint& point);
// Sched-1 re-solved at `point`: the rest of the schedule, in absolute time.
scheduling::Schedule rescheduled(const scheduling::ClosedLoopModel& model,
                                 const DecisionPoint& point);
// The same with `profile` alone at `speed` cells/s (no classes, no measured legs).
scheduling::RunState run_state(const scheduling::PathProfile& profile, double speed,
                               const DecisionPoint& point);
scheduling::Schedule rescheduled(const scheduling::PathProfile& profile, double speed,
                                 const DecisionPoint& point);

// What a closed loop decides with its prices.
struct ClosedLoopPolicy {
  // none: Sched-1's allotments. dp, myopic: the search under way is
  // monitored: at each monitoring point of its outlook it goes on to the
  // next one or stops, comparing the completion the re-solved rest of the
  // schedule predicts either way. `dp`: the optimal stopping rule over the
  // whole outlook (a backward recursion); `myopic`: go on while one more
  // increment, then stopping, beats stopping now. Other legs keep Sched-1's
  // allotments.
  scheduling::Monitor monitor = scheduling::Monitor::none;
  double monitoring_cost = 0;  // processor seconds per monitoring point
};

// The monitor's decision at `point` for a search with `outlook`: Sched-1's
// for the other legs, the search under way's allotment (its work done: stop;
// the next monitoring point's work, or on to completion from the last) and
// the completion predicted. `policy.monitor` is dp or myopic.
Decision monitored_decision(const scheduling::ClosedLoopModel& model, const DecisionPoint& point,
                            const scheduling::SearchOutlook& outlook,
                            const ClosedLoopPolicy& policy);

// The one rescheduler an Execution calls (its Rescheduler function type
// wraps it): `own` prices the open legs, `given_order` (when set) the legs
// that keep the given order while `own`'s are the improved tour's (a Pr-III
// prefix of pr2-cl and pr3-cl). Where the model prices by expected use, each
// leg not begun yet is given the allotment under which it is expected to use
// what was set aside for it (the search under way too when Sched-1 decides
// and it has not begun; a monitor decides it in work itself).
class ClosedLoopRescheduler {
 public:
  ClosedLoopRescheduler(std::shared_ptr<const scheduling::ClosedLoopModel> own,
                        ClosedLoopPolicy policy,
                        std::shared_ptr<const scheduling::ClosedLoopModel> given_order = nullptr);
  Decision operator()(const DecisionPoint& point) const;

 private:
  std::shared_ptr<const scheduling::ClosedLoopModel> own_, given_order_;
  ClosedLoopPolicy policy_;
};

// Sched-1 re-solved at every decision point with `profile` alone.
Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed);

}  // namespace courier
