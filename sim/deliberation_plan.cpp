#include "sim/deliberation_plan.hpp"

#include <algorithm>
#include <stdexcept>

#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"

namespace courier {

DeliberationPlan deliberation_plan(const scheduling::Schedule& schedule) {
  const scheduling::SchedulerTraits* traits = &scheduling::traits(schedule.scheduler);
  DeliberationPlan plan;
  plan.scheduler = schedule.scheduler;
  plan.tour_improvement = schedule.tour_improvement;
  plan.predicted_completion = schedule.predicted_completion;
  plan.prefix = schedule.prefix;
  for (const auto& slice : schedule.processor)
    if (slice.kind == scheduling::SliceKind::tour)
      plan.predicted_improvement_end = std::max(plan.predicted_improvement_end, slice.end);
  plan.plan_all_first = traits->plans_everything_first;
  for (const auto& leg : schedule.legs) {
    LegAllotment a;
    // The baselines plan every path to completion, whatever the profile's cap.
    a.deliberation = traits->plans_until_complete ? kUntilComplete : leg.deliberation;
    a.predicted_begin = leg.begin;
    a.predicted_end = leg.end;
    a.after_arrival = traits->departs_after_arrival;
    plan.legs.push_back(a);
  }
  return plan;
}

Replanner sched1_replanner(const scheduling::PathProfile& profile, LegProfile leg_profile) {
  return [profile, leg_profile = std::move(leg_profile)](const std::vector<double>& legs) {
    if (!leg_profile) return deliberation_plan(scheduling::sched1(profile, legs));
    std::vector<scheduling::PathProfile> profiles;
    for (const double d : legs) profiles.push_back(leg_profile(d));
    return deliberation_plan(scheduling::sched1(profiles, legs));
  };
}

}  // namespace courier
