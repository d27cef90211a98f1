// From a scheduler's Schedule (scheduling/) to the DeliberationPlan the
// execution replays (sim/execution.hpp): the one adapter, used by the CLI,
// the soak and the tests alike, so that what is simulated is exactly what
// was scheduled. The scheduler's traits (scheduling/scheduler.hpp) decide
// the rules: plan until complete, depart only after arrival, plan
// everything before the robot leaves.
#pragma once

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "sim/execution.hpp"

namespace courier {

// Precondition: schedule.scheduler names a row of the scheduler table.
DeliberationPlan deliberation_plan(const scheduling::Schedule& schedule);

// The re-planner the execution calls after tour improvement: Sched-1 with
// `profile` on the improved tour's actual legs, as a plan.
Replanner sched1_replanner(const scheduling::PathProfile& profile);

}  // namespace courier
