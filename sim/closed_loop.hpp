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
#include "sim/execution.hpp"

namespace courier {

// The profile, from now on, of a leg of `distance` cells whose search is
// still incomplete after `work` seconds.
using IncompleteProfile = std::function<scheduling::PathProfile(double distance, double work)>;

// The remaining problem at `point`, priced with `profile` at `speed` cells/s.
scheduling::RunState run_state(const scheduling::PathProfile& profile, double speed,
                               const DecisionPoint& point,
                               const IncompleteProfile& incomplete = nullptr);

// Sched-1 re-solved at `point`: the rest of the schedule, in absolute time.
scheduling::Schedule rescheduled(const scheduling::PathProfile& profile, double speed,
                                 const DecisionPoint& point,
                                 const IncompleteProfile& incomplete = nullptr);

// The rescheduler an Execution calls: rescheduled()'s allotments (the first
// open leg's with its work done) and prediction.
Rescheduler sched1_rescheduler(const scheduling::PathProfile& profile, double speed,
                               IncompleteProfile incomplete = nullptr);

// Monitoring the search under way (Hansen and Zilberstein, "Monitoring and
// control of anytime algorithms", AIJ 2001): its dynamic profile, what the
// calibration measured about legs of its length at monitoring points
// w_0 = 0 < w_1 < ... seconds of work. Given the search is still incomplete
// at w_j: the expected travel if it stops there, the chance it completes
// before w_{j+1}, and if it does, the expected work it then has used and its
// expected travel. The observable is cheap: whether the path is complete.
struct SearchOutlook {
  std::vector<double> work;              // w_j, increasing from 0
  std::vector<double> stop_travel;       // S_j
  std::vector<double> complete_by_next;  // q_j (the last: 0, monitoring ends there)
  std::vector<double> complete_work;     // E[work at completion | in (w_j, w_{j+1}]]
  std::vector<double> complete_travel;   // E[travel | complete in (w_j, w_{j+1}]]
};
// The outlook of a leg of `distance` cells; nothing when too few legs of its
// kind were measured (the leg is then planned as pr1-cl would).
using Outlook = std::function<std::optional<SearchOutlook>(double distance)>;

// pr1-cl whose search under way is monitored: at each monitoring point the
// search goes on to the next one or stops, comparing the completion the
// re-solved rest of the schedule predicts either way (each monitoring point
// costs `monitoring_cost` processor seconds). `dp`: the optimal stopping rule
// over the whole outlook (a backward recursion); `myopic`: go on while one
// more increment, then stopping, beats stopping now. Other legs keep
// Sched-1's allotments. `monitor` is dp or myopic.
Rescheduler monitored_rescheduler(const scheduling::PathProfile& profile, double speed,
                                  IncompleteProfile incomplete, Outlook outlook,
                                  scheduling::Monitor monitor, double monitoring_cost);

}  // namespace courier
