// The closed loop's rescheduler (pr1-cl, pr2-cl, pr3-cl, pr1-dp, pr1-voc) as
// an execution calls it: at every decision point of a run (sim/execution.hpp's
// DecisionPoint) the point is put in the model's terms — the robot's
// remaining travel priced as planned cells at the speed and the rest at the
// profile's unplanned cost per cell — and the policy decides
// (scheduling/closed_loop_policy.hpp: Sched-1's allotments, or a monitor of
// the search under way). Finished legs and planned paths stay.
#pragma once

#include <memory>

#include "scheduling/closed_loop_model.hpp"
#include "scheduling/closed_loop_policy.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/search_outlook.hpp"
#include "sim/execution.hpp"

namespace courier {

// What a closed loop decides with its prices (scheduling/closed_loop_policy.hpp).
using ClosedLoopPolicy = scheduling::MonitorRule;

// `point` in the model's terms, its travel ahead priced by `model`.
scheduling::ClosedLoopPoint closed_loop_point(const scheduling::ClosedLoopModel& model,
                                              const DecisionPoint& point);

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

// The monitor's decision at `point` for a search with `outlook`
// (scheduling::monitored_decision). `policy.monitor` is dp or myopic.
Decision monitored_decision(const scheduling::ClosedLoopModel& model, const DecisionPoint& point,
                            const scheduling::SearchOutlook& outlook,
                            const ClosedLoopPolicy& policy);

// The one rescheduler an Execution calls (its Rescheduler function type
// wraps it): the policy's decision at each point (`own` prices the open
// legs, `given_order` when set a Pr-III prefix's: scheduling::ClosedLoopPolicy).
class ClosedLoopRescheduler {
 public:
  ClosedLoopRescheduler(std::shared_ptr<const scheduling::ClosedLoopModel> own,
                        ClosedLoopPolicy policy,
                        std::shared_ptr<const scheduling::ClosedLoopModel> given_order = nullptr);
  explicit ClosedLoopRescheduler(std::shared_ptr<const scheduling::ClosedLoopPolicy> policy);
  Decision operator()(const DecisionPoint& point) const;

 private:
  std::shared_ptr<const scheduling::ClosedLoopPolicy> policy_;
};

// Sched-1 re-solved at every decision point with `profile` alone.
Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed);

}  // namespace courier
