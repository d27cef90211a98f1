#include "sim/closed_loop.hpp"

#include <algorithm>

namespace courier {

scheduling::RunState run_state(const scheduling::PathProfile& profile, double speed,
                               const DecisionPoint& point, const IncompleteProfile& incomplete) {
  scheduling::RunState state;
  state.now = point.now;
  for (const DecisionPoint::Travel& t : point.ahead)
    state.robot_busy += t.planned_cells / speed + profile.unplanned_travel(t.unplanned_distance);
  state.open = point.open_distances;
  if (state.open.empty() || !(point.work_done > 0)) return state;
  // A slice never outruns its leg's useful planning; clamp the rounding.
  state.work_done = std::min(point.work_done, profile.max_useful_deliberation(state.open.front()));
  if (incomplete && state.open.front() > 0)
    state.first_profile = incomplete(state.open.front(), point.work_done);
  return state;
}

scheduling::Schedule rescheduled(const scheduling::PathProfile& profile, double speed,
                                 const DecisionPoint& point, const IncompleteProfile& incomplete) {
  return scheduling::sched1_from(profile, run_state(profile, speed, point, incomplete));
}

Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed,
                               IncompleteProfile incomplete) {
  return [profile, speed, incomplete = std::move(incomplete)](const DecisionPoint& point) {
    const scheduling::RunState state = run_state(profile, speed, point, incomplete);
    const scheduling::Schedule rest = scheduling::sched1_from(profile, state);
    Decision decision;
    for (const scheduling::LegPlan& leg : rest.legs)
      decision.allotments.push_back(leg.deliberation);
    if (!decision.allotments.empty()) decision.allotments.front() += point.work_done;
    decision.predicted_completion = rest.predicted_completion;
    return decision;
  };
}

}  // namespace courier
