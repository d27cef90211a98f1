// From a scheduler's Schedule (scheduling/) to the DeliberationPlan the
// execution replays (sim/execution.hpp): the one adapter, used by the CLI,
// the soak and the tests alike, so that what is simulated is exactly what
// was scheduled. The scheduler's traits (scheduling/scheduler.hpp) decide
// the rules: plan until complete, depart only after arrival, plan
// everything before the robot leaves.
#pragma once

#include <functional>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "sim/execution.hpp"

namespace courier {

DeliberationPlan deliberation_plan(const scheduling::Schedule& schedule);

// The profile of a leg of `distance` cells, where profiles are conditioned
// on leg length (tools/scenario/profile_classes.hpp); null: one profile for
// every leg.
using LegProfile = std::function<scheduling::PathProfile(double distance)>;

// The re-planner the execution calls after tour improvement: Sched-1 with
// `profile` (or each leg's own, by `leg_profile`) on the improved tour's
// actual legs, as a plan.
Replanner sched1_replanner(const scheduling::PathProfile& profile,
                           LegProfile leg_profile = nullptr);

}  // namespace courier
