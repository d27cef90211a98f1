// RunState: what is left of Pr-I in the middle of a run, the problem a
// closed-loop scheduler (pr1-cl, pr2-cl, pr3-cl) solves again at every
// decision point: each arrival and each end of a planning slice.
//
// At `now` the robot needs `robot_busy` more seconds before it stands at the
// start of the first open leg: the rest of the leg it is on plus the legs
// already planned, whose travel planning can no longer change. The open legs
// still need planning, in tour order; the first may be partly planned
// (`work_done` seconds, a suspended search the processor is running now).
//
// Sched-1 on that problem is the optimal rest of the schedule: the first
// open leg follows the profile shifted by its work done
// (PathProfile::after), and the robot's remaining travel is a leg planning
// cannot shorten. By Bellman's principle, when the state is the one the
// schedule predicted, the answer is the rest of that schedule (tested in
// tests/scheduling/run_state_test.cpp).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling {

struct RunState {
  double now = 0;
  double robot_busy = 0;     // seconds; >= 0
  std::vector<double> open;  // distances d_i of the legs still to plan
  double work_done = 0;      // seconds of planning open[0] has had
  // What more planning buys open[0] from now on, when its search says more
  // than its work done (a search still incomplete after it has a steeper
  // profile than the average leg's: closed_loop.hpp). Unset:
  // profile.after(work_done / d).
  std::optional<PathProfile> first_profile;
  // The open legs' own profiles (conditioned on their length), in order;
  // empty: `profile` for every one. open[0]'s is shifted by its work done
  // unless first_profile says more. Not owned: the closed-loop model's, valid
  // as long as it (a decision asks for every open leg's, so none is copied).
  std::vector<const PathProfile*> open_profiles;
  // Pr-III in its prefix: the open legs are the prefix's, and `window`
  // seconds of tour improvement follow their planning, which the robot waits
  // for at the prefix's end. The rest is then max(E, Delta + window), the
  // prefix's objective in Pr-III (sched1.hpp's terminal value), with the
  // improvement in the schedule as a tour slice. 0: none.
  double window = 0;
};

// The rest of the schedule from `state`, in absolute time: one leg per open
// leg, the processor's slices from now, legs beginning no earlier than
// now + robot_busy; predicted_completion is the expected end of the tour
// (now + robot_busy when no leg is open), or of the prefix and its window. The first open leg's
// deliberation is what it gets from now on, on its own profile (the schedule's prefix is 1 when
// that profile is not `profile`: check_feasible(schedule, profile, first leg's profile) holds); the
// others' is their total. Throws std::invalid_argument for a negative or non-finite field, work
// done beyond the first leg's useful planning or beyond now.
Schedule sched1_from(const PathProfile& profile, const RunState& state);
// sched1_from(profile, state).predicted_completion, the same arithmetic,
// without building the schedule (a monitor asks it at every point of its
// outlook, twice).
double sched1_completion(const PathProfile& profile, const RunState& state);

// sched1_completion for states that differ only in `now` and `robot_busy`,
// nothing under way (a monitor values stopping at every point of its
// outlook so): the open legs' part of Sched-1 is solved once
// (detail::Sched1Tail), to the same bits. `state` must outlive this; its
// work_done and first_profile must be unset.
class RestCompletion {
 public:
  RestCompletion(const PathProfile& profile, const RunState& state);
  ~RestCompletion();
  double at(double now, double robot_busy) const;

 private:
  const PathProfile& profile_;
  const RunState& state_;
  std::unique_ptr<const detail::Sched1Tail> tail_;  // null: nothing open
};

}  // namespace courier::scheduling
