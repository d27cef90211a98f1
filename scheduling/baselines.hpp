// Baseline schedulers, the yardsticks for Sched-1 (none of them is optimal).
//   none        no path planning: E = sum T(d_i, 0).
//   plan-first  plan every path fully before moving: wait for the expected
//               cost of complete plans, sum d_i complete_at(), then travel
//               each leg fully planned (d_i y_m; the paper's a d / v).
//   greedy      at each location, plan the next leg fully while the robot
//               waits, then travel it; planning never overlaps travel.
// Each throws std::invalid_argument for empty, negative or non-finite legs.
#pragma once

#include <span>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling {

Schedule schedule_none(const PathProfile& profile, std::span<const double> legs);
Schedule schedule_plan_first(const PathProfile& profile, std::span<const double> legs);
Schedule schedule_greedy(const PathProfile& profile, std::span<const double> legs);

}  // namespace courier::scheduling
