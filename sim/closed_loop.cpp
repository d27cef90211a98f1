#include "sim/closed_loop.hpp"

#include <algorithm>
#include <vector>

namespace courier {

scheduling::RunState run_state(const scheduling::PathProfile& profile, double speed,
                               const DecisionPoint& point, const IncompleteProfile& incomplete,
                               const LegProfile& leg_profile) {
  scheduling::RunState state;
  state.now = point.now;
  for (const DecisionPoint::Travel& t : point.ahead)
    state.robot_busy += t.planned_cells / speed + profile.unplanned_travel(t.unplanned_distance);
  state.open = point.open_distances;
  state.window = point.window;
  if (leg_profile)
    for (const double d : state.open) state.open_profiles.push_back(leg_profile(d));
  if (state.open.empty() || !(point.work_done > 0)) return state;
  // A slice never outruns its leg's useful planning; clamp the rounding.
  const scheduling::PathProfile& first = leg_profile ? state.open_profiles.front() : profile;
  state.work_done = std::min(point.work_done, first.max_useful_deliberation(state.open.front()));
  if (incomplete && state.open.front() > 0)
    state.first_profile = incomplete(state.open.front(), point.work_done);
  return state;
}

scheduling::Schedule rescheduled(const scheduling::PathProfile& profile, double speed,
                                 const DecisionPoint& point, const IncompleteProfile& incomplete,
                                 const LegProfile& leg_profile) {
  return scheduling::sched1_from(profile,
                                 run_state(profile, speed, point, incomplete, leg_profile));
}

namespace {

// The execution's decision from the re-solved rest of the schedule: the
// first open leg's allotment counts its work done.
Decision decision_from(const scheduling::Schedule& rest, const DecisionPoint& point) {
  Decision decision;
  for (const scheduling::LegPlan& leg : rest.legs) decision.allotments.push_back(leg.deliberation);
  if (!decision.allotments.empty()) decision.allotments.front() += point.work_done;
  decision.predicted_completion = rest.predicted_completion + point.rest;
  return decision;
}

// The completion predicted when the search under way stops at `t` and its leg
// then takes `travel` seconds, the other open legs re-solved (Sched-1).
double completion_if_stopped(const scheduling::PathProfile& profile,
                             const scheduling::RunState& now_state, double t, double travel) {
  scheduling::RunState s;
  s.now = t;
  // The robot travels on meanwhile; once it stands at the leg's start it waits.
  s.robot_busy = std::max(0.0, now_state.robot_busy - (t - now_state.now)) + travel;
  s.open.assign(now_state.open.begin() + 1, now_state.open.end());
  if (!now_state.open_profiles.empty())
    s.open_profiles.assign(now_state.open_profiles.begin() + 1, now_state.open_profiles.end());
  return scheduling::sched1_from(profile, s).predicted_completion;
}

}  // namespace

Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed,
                               IncompleteProfile incomplete, LegProfile leg_profile) {
  return [profile, speed, incomplete = std::move(incomplete),
          leg_profile = std::move(leg_profile)](const DecisionPoint& point) {
    return decision_from(rescheduled(profile, speed, point, incomplete, leg_profile), point);
  };
}

Rescheduler monitored_rescheduler(const scheduling::PathProfile& profile, double speed,
                                  IncompleteProfile incomplete, Outlook outlook,
                                  scheduling::Monitor monitor, double monitoring_cost,
                                  LegProfile leg_profile) {
  return [=](const DecisionPoint& point) {
    const scheduling::RunState state = run_state(profile, speed, point, incomplete, leg_profile);
    Decision decision = decision_from(scheduling::sched1_from(profile, state), point);
    if (point.open_distances.empty() || !(point.open_distances.front() > 0)) return decision;
    const std::optional<scheduling::SearchOutlook> o = outlook(point.open_distances.front());
    if (!o || o->work.empty()) return decision;
    // The monitoring point the search stands at (the last one its work reached).
    std::size_t j = 0;
    while (j + 1 < o->work.size() && o->work[j + 1] <= point.work_done * (1 + 1e-9) + 1e-12) ++j;
    const std::size_t last = o->work.size() - 1;
    // Along the chain of "still incomplete" states: the time each point is
    // reached, stopping's value there, and going on one step (from the last
    // point, to completion: its chance is 1).
    std::vector<double> at(last + 1, point.now), stop(last + 1, 0), done(last + 1, 0);
    for (std::size_t i = j; i <= last; ++i) {
      if (i > j) at[i] = at[i - 1] + (o->work[i] - o->work[i - 1]) + monitoring_cost;
      stop[i] = completion_if_stopped(profile, state, at[i], o->stop_travel[i]);
      done[i] = completion_if_stopped(profile, state,
                                      at[i] + (o->complete_work[i] - o->work[i]) + monitoring_cost,
                                      o->complete_travel[i]);
    }
    auto go_on = [&](std::size_t i, double next_value) {
      const double q = o->complete_by_next[i];
      return q * done[i] + (1 - q) * next_value;
    };
    bool continue_now = false;
    double value = stop[j];
    if (monitor == scheduling::Monitor::myopic) {
      const double one_more = go_on(j, j < last ? stop[j + 1] : done[j]);
      continue_now = one_more < stop[j];
      value = std::min(one_more, stop[j]);
    } else {
      double v = done[last];  // past the last point: never reached (its chance 1)
      for (std::size_t i = last + 1; i-- > j;) {
        const double on = go_on(i, v);
        if (i == j) continue_now = on < stop[i];
        v = std::min(stop[i], on);
      }
      value = v;
    }
    // The search goes on to the next monitoring point (from the last, on to
    // completion), or stops now.
    double until = o->work[std::min(j + 1, last)];
    if (j == last) {
      const double chunk = std::max(o->final_work - o->work[last], o->work[last] - o->work[0]);
      until = std::max(o->final_work, point.work_done + chunk);
    }
    decision.allotments.front() = continue_now ? until : point.work_done;
    decision.predicted_completion = value + point.rest;
    return decision;
  };
}

}  // namespace courier
