#include "scheduling/run_state.hpp"

#include <algorithm>
#include <cmath>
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

Schedule sched1_from(const PathProfile& profile, const RunState& state) {
  require_time(state.now, "now");
  require_time(state.robot_busy, "robot_busy");
  require_time(state.work_done, "work_done");
  require_time(state.window, "window");
  for (double d : state.open) require_time(d, "an open leg's distance");
  if (!state.open_profiles.empty() && state.open_profiles.size() != state.open.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: one profile per open leg, or none");
  auto profile_of = [&](std::size_t i) -> const PathProfile& {
    return state.open_profiles.empty() ? profile : state.open_profiles[i];
  };
  if (state.work_done > 0 &&
      (state.open.empty() ||
       state.work_done > profile_of(0).max_useful_deliberation(state.open[0]) * (1 + 1e-12)))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: work done on a leg beyond its useful planning");
  if (state.work_done > state.now)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "run state: more work done than time has passed");

  detail::TimelineBuilder builder(profile, SchedulerId::pr1, state.open.size());
  builder.resume_at(state.now, state.now + state.robot_busy);
  if (state.open.empty()) return builder.finish();

  // The remaining problem as heterogeneous Sched-1: the robot's travel first
  // (one "cell" taking robot_busy whatever the planning), then the open legs,
  // the first with its work done taken off the curve.
  std::vector<PathProfile> profiles;
  std::vector<double> legs;
  if (state.robot_busy > 0) {
    profiles.push_back(PathProfile::piecewise({{0.0, state.robot_busy}}));
    legs.push_back(1.0);
  }
  const std::size_t first = legs.size();
  for (std::size_t i = 0; i < state.open.size(); ++i) {
    profiles.push_back(profile_of(i));
    legs.push_back(state.open[i]);
  }
  const bool own_profile = state.first_profile || state.work_done > 0;
  if (state.first_profile)
    profiles[first] = *state.first_profile;
  else if (state.open[0] > 0 && state.work_done > 0)
    profiles[first] = profile_of(0).after(state.work_done / state.open[0]);
  const std::vector<double> more = detail::sched1_deliberation(profiles, legs, state.window);
  for (std::size_t i = 0; i < state.open.size(); ++i) {
    builder.use_profile(profiles[first + i]);
    builder.add_leg(state.open[i], more[first + i]);
  }
  builder.add_tour_improvement(state.window);
  const double end = std::max(builder.robot_time(), builder.processor_time());
  Schedule rest = builder.finish(own_profile ? 1 : 0);
  rest.predicted_completion = end;
  return rest;
}

}  // namespace courier::scheduling
