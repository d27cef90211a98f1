#include "scheduling/closed_loop_policy.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include "scheduling/sched1.hpp"

namespace courier::scheduling {

RunState run_state(const ClosedLoopModel& model, const ClosedLoopPoint& point) {
  return model.state(point.now, point.robot_busy, point.open, point.work_done, point.window);
}

namespace {

// The decision from the re-solved rest of the schedule: the first open leg's
// allotment counts its work done.
ClosedLoopDecision decision_from(const Schedule& rest, const ClosedLoopPoint& point) {
  ClosedLoopDecision decision;
  for (const LegPlan& leg : rest.legs) decision.allotments.push_back(leg.deliberation);
  if (!decision.allotments.empty()) decision.allotments.front() += point.work_done;
  decision.predicted_completion = rest.predicted_completion + point.rest;
  return decision;
}

// The completion predicted when the search under way stops at `t` and its
// leg then takes `travel` seconds, the other open legs re-solved (Sched-1).
// The state after the stop is the same at every point but for its time and
// the robot's travel: its open legs are solved once (RestCompletion).
class StoppedSearch {
 public:
  StoppedSearch(const PathProfile& profile, const RunState& now_state)
      : now_(now_state.now),
        busy_(now_state.robot_busy),
        after_(rest_of(now_state)),
        rest_(profile, after_) {}
  double completion(double t, double travel) const {
    // The robot travels on meanwhile; once it stands at the leg's start it waits.
    return rest_.at(t, std::max(0.0, busy_ - (t - now_)) + travel);
  }

 private:
  static RunState rest_of(const RunState& now_state) {
    RunState after;
    after.open.assign(now_state.open.begin() + 1, now_state.open.end());
    if (!now_state.open_profiles.empty())
      after.open_profiles.assign(now_state.open_profiles.begin() + 1,
                                 now_state.open_profiles.end());
    return after;
  }

  double now_, busy_;
  RunState after_;
  RestCompletion rest_;
};

// Along the outlook's chain of "still incomplete" states from point j (the
// last one the search's work reached): the time each point is reached, and
// the completion predicted if the search stops there or completes before
// the next (from the last point, on to completion: its chance is 1). Only
// points up to `through` are valued (the myopic rule looks one ahead).
struct StoppingChain {
  std::size_t j = 0;
  std::vector<double> at, stop, done;
};

std::size_t reached(const SearchOutlook& o, double work_done) {
  std::size_t j = 0;
  while (j + 1 < o.work.size() && o.work[j + 1] <= work_done * (1 + 1e-9) + 1e-12) ++j;
  return j;
}

StoppingChain stopping_chain(const PathProfile& profile, const RunState& state,
                             const SearchOutlook& o, const ClosedLoopPoint& point,
                             double monitoring_cost, std::size_t through) {
  StoppingChain c;
  const double work_done = point.work_done;
  c.j = reached(o, work_done);
  const std::size_t last = o.work.size() - 1;
  // Monitoring is charged where the execution charges it: at this decision
  // when it is a monitoring point (whatever is decided), and at each later
  // point the search reaches incomplete; never when a search completes.
  c.at.assign(last + 1, state.now + point.monitoring);
  c.stop.assign(last + 1, 0);
  c.done.assign(last + 1, 0);
  // The search stands at point j or past it: the work still to do is
  // counted from what it has done.
  const double from = std::max(o.work[c.j], work_done);
  const StoppedSearch stopped(profile, state);
  for (std::size_t i = c.j; i <= std::min(last, through); ++i) {
    const double so_far = i == c.j ? from : o.work[i];
    if (i > c.j)
      c.at[i] = c.at[i - 1] + (o.work[i] - (i == c.j + 1 ? from : o.work[i - 1])) + monitoring_cost;
    c.stop[i] = stopped.completion(c.at[i], o.stop_travel[i]);
    c.done[i] = stopped.completion(c.at[i] + std::max(0.0, o.complete_work[i] - so_far),
                                   o.complete_travel[i]);
  }
  return c;
}

// Whether the search goes on from the chain's point j, and the completion
// the choice predicts.
std::pair<bool, double> choose(const StoppingChain& c, const SearchOutlook& o, Monitor monitor) {
  const std::size_t j = c.j, last = o.work.size() - 1;
  auto go_on = [&](std::size_t i, double next_value) {
    const double q = o.complete_by_next[i];
    return q * c.done[i] + (1 - q) * next_value;
  };
  if (monitor == Monitor::myopic) {
    const double one_more = go_on(j, j < last ? c.stop[j + 1] : c.done[j]);
    return {one_more < c.stop[j], std::min(one_more, c.stop[j])};
  }
  bool continue_now = false;
  double v = c.done[last];  // past the last point: never reached (its chance 1)
  for (std::size_t i = last + 1; i-- > j;) {
    const double on = go_on(i, v);
    if (i == j) continue_now = on < c.stop[i];
    v = std::min(c.stop[i], on);
  }
  return {continue_now, v};
}

// `decision` (Sched-1's) with the search under way monitored.
void monitor_search(const ClosedLoopModel& model, const RunState& state,
                    const ClosedLoopPoint& point, const SearchOutlook& o, const MonitorRule& rule,
                    ClosedLoopDecision& decision) {
  // The myopic rule values point j and the next; the DP every point.
  const std::size_t through =
      rule.monitor == Monitor::myopic ? reached(o, point.work_done) + 1 : o.work.size() - 1;
  const StoppingChain chain =
      stopping_chain(model.profile(), state, o, point, rule.monitoring_cost, through);
  const auto [continue_now, value] = choose(chain, o, rule.monitor);
  // The search goes on to the next monitoring point (from the last, on to
  // completion), or stops now.
  const std::size_t j = chain.j, last = o.work.size() - 1;
  double until = o.work[std::min(j + 1, last)];
  if (j == last) {
    const double chunk = std::max(o.final_work - o.work[last], o.work[last] - o.work[0]);
    until = std::max(o.final_work, point.work_done + chunk);
  }
  decision.allotments.front() = continue_now ? until : point.work_done;
  decision.predicted_completion = value + point.rest;
}

bool monitorable(const ClosedLoopPoint& point) {
  return !point.open.empty() && point.open.front() > 0;
}

}  // namespace

ClosedLoopDecision monitored_decision(const ClosedLoopModel& model, const ClosedLoopPoint& point,
                                      const SearchOutlook& outlook, const MonitorRule& rule) {
  const RunState state = run_state(model, point);
  ClosedLoopDecision decision = decision_from(sched1_from(model.profile(), state), point);
  if (monitorable(point) && !outlook.work.empty())
    monitor_search(model, state, point, outlook, rule, decision);
  return decision;
}

ClosedLoopPolicy::ClosedLoopPolicy(std::shared_ptr<const ClosedLoopModel> own, MonitorRule rule,
                                   std::shared_ptr<const ClosedLoopModel> given_order)
    : own_(std::move(own)), given_order_(std::move(given_order)), rule_(rule) {}

ClosedLoopDecision ClosedLoopPolicy::decide(const ClosedLoopPoint& point, bool first_only) const {
  const ClosedLoopModel& m = model(point.given_order);
  const RunState state = run_state(m, point);
  ClosedLoopDecision decision = decision_from(sched1_from(m.profile(), state), point);
  const bool monitored = rule_.monitor != Monitor::none;
  if (monitored && monitorable(point))
    if (const SearchOutlook* o = m.outlook(point.open.front()))
      monitor_search(m, state, point, *o, rule_, decision);
  if (!m.prices_by_use()) return decision;
  // Each leg not begun yet under the allotment for the use set aside; the
  // search under way keeps its allotment unless Sched-1 decides it and it has
  // not begun.
  const std::size_t mapped = first_only ? 1 : decision.allotments.size();
  for (std::size_t i = 0; i < std::min(mapped, decision.allotments.size()); ++i) {
    if (i == 0 && (monitored || point.work_done != 0)) continue;
    decision.allotments[i] = m.allotment_for_use(point.open[i], decision.allotments[i]);
  }
  return decision;
}

}  // namespace courier::scheduling
