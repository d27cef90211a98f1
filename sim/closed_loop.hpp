// Closed-loop rescheduling for the -cl schedulers (pr1-cl, pr2-cl, pr3-cl):
// at every decision point of a run (sim/execution.hpp's DecisionPoint) the
// remaining Pr-I is solved again (scheduling/run_state.hpp) from what the run
// knows: the time, the robot's remaining travel (planned cells at the speed,
// the rest at the profile's unplanned cost per cell), the work the search
// under way has done, and the open legs. Finished legs and planned paths stay.
//
// A search still incomplete after w seconds is not an average leg: the legs
// whose plans come cheap have finished by then, and what is left needs more.
// An IncompleteProfile says what more planning buys such a leg (measured by
// calibration: tools/runs/planning.hpp builds it from the legs' spread);
// without one the average profile shifted by w is used.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/scheduler.hpp"
#include "scheduling/search_outlook.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/execution.hpp"

namespace courier {

// The profile, from now on, of a leg of `distance` cells whose search is
// still incomplete after `work` seconds.
using IncompleteProfile = std::function<scheduling::PathProfile(double distance, double work)>;

// The remaining problem at `point`, priced with `profile` at `speed` cells/s
// (each open leg with its own profile when `leg_profile` gives them).
scheduling::RunState run_state(const scheduling::PathProfile& profile, double speed,
                               const DecisionPoint& point,
                               const IncompleteProfile& incomplete = nullptr,
                               const LegProfile& leg_profile = nullptr);

// Sched-1 re-solved at `point`: the rest of the schedule, in absolute time.
scheduling::Schedule rescheduled(const scheduling::PathProfile& profile, double speed,
                                 const DecisionPoint& point,
                                 const IncompleteProfile& incomplete = nullptr,
                                 const LegProfile& leg_profile = nullptr);

// The rescheduler an Execution calls: rescheduled()'s allotments (the first
// open leg's with its work done) and prediction.
Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed,
                               IncompleteProfile incomplete = nullptr,
                               LegProfile leg_profile = nullptr);

// Monitoring the search under way: its SearchOutlook (scheduling/search_outlook.hpp).
// The outlook of a leg of `distance` cells; nothing when too few legs of its
// kind were measured (the leg is then planned as pr1-cl would).
using Outlook = std::function<std::optional<scheduling::SearchOutlook>(double distance)>;

// pr1-cl whose search under way is monitored: at each monitoring point the
// search goes on to the next one or stops, comparing the completion the
// re-solved rest of the schedule predicts either way (each monitoring point
// costs `monitoring_cost` processor seconds). `dp`: the optimal stopping rule
// over the whole outlook (a backward recursion); `myopic`: go on while one
// more increment, then stopping, beats stopping now. Other legs keep
// Sched-1's allotments. `monitor` is dp or myopic.
Rescheduler monitored_rescheduler(const scheduling::PathProfile& profile, double speed,
                                  IncompleteProfile incomplete, Outlook outlook,
                                  scheduling::Monitor monitor, double monitoring_cost,
                                  LegProfile leg_profile = nullptr);

}  // namespace courier
