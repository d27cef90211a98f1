#include "scheduling/run_state.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {
namespace {

void require_time(double value, const char* field) {
  if (!(std::isfinite(value) && value >= 0))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          std::string("run state: ") + field + " must be a finite number >= 0");
}

}  // namespace

namespace {

void validate(const PathProfile& profile, const RunState& state) {
  require_time(state.now, "now");
  require_time(state.robot_busy, "robot_busy");
  require_time(state.work_done, "work_done");
  require_time(state.window, "window");
  for (double d : state.open) require_time(d, "an open leg's distance");
  if (!state.open_profiles.empty() && state.open_profiles.size() != state.open.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: one profile per open leg, or none");
  const PathProfile& first = state.open_profiles.empty() ? profile : *state.open_profiles[0];
  if (state.work_done > 0 &&
      (state.open.empty() ||
       state.work_done > first.max_useful_deliberation(state.open[0]) * (1 + 1e-12)))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: work done on a leg beyond its useful planning");
  if (state.work_done > state.now)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: more work done than time has passed");
}

// The remaining problem as heterogeneous Sched-1: the robot's travel first
// (one "cell" taking robot_busy whatever the planning), then the open legs,
// the first with its work done taken off the curve. Solved in place: the
// profiles point into it and the state.
struct RestProblem {
  std::optional<PathProfile> busy, shifted;
  std::vector<const PathProfile*> profiles;
  std::vector<double> legs, more;
  std::size_t first = 0;

  RestProblem(const PathProfile& profile, const RunState& state) {
    const std::size_t n = state.open.size() + 1;
    profiles.reserve(n);
    legs.reserve(n);
    if (state.robot_busy > 0) {
      busy = PathProfile::piecewise({{0.0, state.robot_busy}});
      profiles.push_back(&*busy);
      legs.push_back(1.0);
    }
    first = legs.size();
    for (std::size_t i = 0; i < state.open.size(); ++i) {
      profiles.push_back(state.open_profiles.empty() ? &profile : state.open_profiles[i]);
      legs.push_back(state.open[i]);
    }
    if (state.first_profile) {
      profiles[first] = &*state.first_profile;
    } else if (state.open[0] > 0 && state.work_done > 0) {
      shifted = profiles[first]->after(state.work_done / state.open[0]);
      profiles[first] = &*shifted;
    }
    more = detail::sched1_deliberation(std::span<const PathProfile* const>(profiles), legs,
                                       state.window);
  }
  RestProblem(const RestProblem&) = delete;
  RestProblem& operator=(const RestProblem&) = delete;

  const PathProfile& profile_of(std::size_t i) const { return *profiles[first + i]; }
  double deliberation(std::size_t i) const { return more[first + i]; }
};

// Where the schedule of the open legs ends, from the processor free at
// `now` and the robot at now + robot_busy: TimelineBuilder's arithmetic
// (add_leg's clamp and travel, add_tour_improvement's slice) without the
// schedule. `profile_of(i)`, `deliberation_of(i)`: open leg i's.
template <typename ProfileOf, typename DeliberationOf>
double timeline_end(const RunState& state, double now, double robot_busy,
                    const ProfileOf& profile_of, const DeliberationOf& deliberation_of) {
  detail::TimelineClock clock{now, now + robot_busy};
  for (std::size_t i = 0; i < state.open.size(); ++i) {
    const PathProfile& p = profile_of(i);
    const double d = state.open[i];
    const double delta = std::clamp(deliberation_of(i), 0.0, p.max_useful_deliberation(d));
    clock.place(delta, p.travel_time(d, delta));
  }
  if (state.window > 0) clock.processor += state.window;
  return std::max(clock.robot, clock.processor);
}

}  // namespace

Schedule sched1_from(const PathProfile& profile, const RunState& state) {
  validate(profile, state);
  detail::TimelineBuilder builder(profile, SchedulerId::pr1, state.open.size());
  builder.resume_at(state.now, state.now + state.robot_busy);
  if (state.open.empty()) return builder.finish();
  const RestProblem rest(profile, state);
  for (std::size_t i = 0; i < state.open.size(); ++i) {
    builder.use_profile(rest.profile_of(i));
    builder.add_leg(state.open[i], rest.deliberation(i));
  }
  builder.add_tour_improvement(state.window);
  const double end = std::max(builder.robot_time(), builder.processor_time());
  const bool own_profile = state.first_profile || state.work_done > 0;
  Schedule schedule = builder.finish(own_profile ? 1 : 0);
  schedule.predicted_completion = end;
  return schedule;
}

double sched1_completion(const PathProfile& profile, const RunState& state) {
  validate(profile, state);
  if (state.open.empty()) return state.now + state.robot_busy;
  const RestProblem rest(profile, state);
  return timeline_end(
      state, state.now, state.robot_busy,
      [&](std::size_t i) -> const PathProfile& { return rest.profile_of(i); },
      [&](std::size_t i) { return rest.deliberation(i); });
}

RestCompletion::RestCompletion(const PathProfile& profile, const RunState& state)
    : profile_(profile), state_(state) {
  assert(!(state.work_done > 0) && !state.first_profile);
  validate(profile, state);
  if (state.open.empty()) return;
  std::vector<const PathProfile*> profiles = state.open_profiles;
  if (profiles.empty()) profiles.assign(state.open.size(), &profile);
  tail_ = std::make_unique<const detail::Sched1Tail>(std::move(profiles), state.open, state.window);
}

RestCompletion::~RestCompletion() = default;

double RestCompletion::at(double now, double robot_busy) const {
  require_time(now, "now");
  require_time(robot_busy, "robot_busy");
  if (!tail_) return now + robot_busy;
  // As RestProblem: the robot's travel a first leg of one "cell".
  std::optional<PathProfile> busy;
  if (robot_busy > 0) busy = PathProfile::piecewise({{0.0, robot_busy}});
  const std::vector<double> more = tail_->deliberation(busy ? &*busy : nullptr, 1.0);
  const std::size_t first = busy ? 1 : 0;
  return timeline_end(
      state_, now, robot_busy,
      [&](std::size_t i) -> const PathProfile& {
        return state_.open_profiles.empty() ? profile_ : *state_.open_profiles[i];
      },
      [&](std::size_t i) { return more[first + i]; });
}

}  // namespace courier::scheduling
