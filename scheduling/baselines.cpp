#include "scheduling/baselines.hpp"

#include "scheduling/detail/timeline.hpp"

namespace courier::scheduling {

using detail::TimelineBuilder;

Schedule schedule_none(const PathProfile& profile, std::span<const double> legs) {
  detail::validate_legs(legs);
  TimelineBuilder builder(profile, SchedulerId::none);
  for (double d : legs) builder.add_leg(d, 0.0);
  return builder.finish();
}

Schedule schedule_plan_first(const PathProfile& profile, std::span<const double> legs) {
  detail::validate_legs(legs);
  TimelineBuilder builder(profile, SchedulerId::plan_first);
  // The robot may not move before every path is planned, so the legs' own
  // start times (after their own planning) are not enough: wait for all.
  double total = 0;
  for (double d : legs) total += profile.complete_deliberation(d);
  builder.robot_waits_until(total);
  for (double d : legs) builder.add_complete_leg(d);
  return builder.finish();
}

Schedule schedule_greedy(const PathProfile& profile, std::span<const double> legs) {
  detail::validate_legs(legs);
  TimelineBuilder builder(profile, SchedulerId::greedy);
  for (double d : legs) {
    builder.processor_waits_for_robot();
    builder.add_complete_leg(d);
  }
  return builder.finish();
}

}  // namespace courier::scheduling
