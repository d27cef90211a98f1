#include "sim/closed_loop.hpp"

#include <utility>
#include <vector>

namespace courier {

namespace sch = courier::scheduling;

sch::ClosedLoopPoint closed_loop_point(const sch::ClosedLoopModel& model,
                                       const DecisionPoint& point) {
  sch::ClosedLoopPoint p;
  p.now = point.now;
  for (const DecisionPoint::Travel& t : point.ahead)
    p.robot_busy += model.travel(t.planned_cells, t.unplanned_distance);
  p.open = point.open_distances;
  p.work_done = point.work_done;
  p.given_order = point.given_order;
  p.window = point.window;
  p.rest = point.rest;
  p.monitoring = point.monitoring;
  return p;
}

sch::RunState run_state(const sch::ClosedLoopModel& model, const DecisionPoint& point) {
  return sch::run_state(model, closed_loop_point(model, point));
}

sch::Schedule rescheduled(const sch::ClosedLoopModel& model, const DecisionPoint& point) {
  return sch::sched1_from(model.profile(), run_state(model, point));
}

namespace {

sch::ClosedLoopModel profile_only(const sch::PathProfile& profile, double speed) {
  return sch::ClosedLoopModel({.profile = profile, .speed = speed});
}

Decision execution_decision(sch::ClosedLoopDecision d) {
  return {.allotments = std::move(d.allotments), .predicted_completion = d.predicted_completion};
}

}  // namespace

sch::RunState run_state(const sch::PathProfile& profile, double speed, const DecisionPoint& point) {
  return run_state(profile_only(profile, speed), point);
}

sch::Schedule rescheduled(const sch::PathProfile& profile, double speed,
                          const DecisionPoint& point) {
  return rescheduled(profile_only(profile, speed), point);
}

Decision monitored_decision(const sch::ClosedLoopModel& model, const DecisionPoint& point,
                            const sch::SearchOutlook& outlook, const ClosedLoopPolicy& policy) {
  return execution_decision(
      sch::monitored_decision(model, closed_loop_point(model, point), outlook, policy));
}

ClosedLoopRescheduler::ClosedLoopRescheduler(
    std::shared_ptr<const sch::ClosedLoopModel> own, ClosedLoopPolicy policy,
    std::shared_ptr<const sch::ClosedLoopModel> given_order)
    : policy_(std::make_shared<const sch::ClosedLoopPolicy>(std::move(own), policy,
                                                            std::move(given_order))) {}

ClosedLoopRescheduler::ClosedLoopRescheduler(std::shared_ptr<const sch::ClosedLoopPolicy> policy)
    : policy_(std::move(policy)) {}

Decision ClosedLoopRescheduler::operator()(const DecisionPoint& point) const {
  const sch::ClosedLoopModel& model = policy_->model(point.given_order);
  return execution_decision(policy_->decide(closed_loop_point(model, point)));
}

Rescheduler sched1_rescheduler(const sch::PathProfile& profile, double speed) {
  return ClosedLoopRescheduler(
      std::make_shared<const sch::ClosedLoopModel>(profile_only(profile, speed)), {});
}

}  // namespace courier
