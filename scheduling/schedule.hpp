// Schedule: a deliberation schedule and its predicted timeline, the common
// result of every scheduler (Sched-1/Pr-I, Sched-2/Pr-II, Pr-III, baselines).
//
// The robot travels the legs in order; leg i runs from begin to end and may
// start only when its path planning (all of it) is done. The one processor
// runs the slices in `processor`, each either path planning for one leg or
// tour improvement. Legs marked `expected` belong to the expected improved
// tour (Sched-2, Pr-III): k' equal legs of length g(t)/k', a prediction, not
// the legs the robot will actually drive.
// check_feasible (scheduling/feasibility.hpp) states the invariants.
#pragma once

#include <cstddef>
#include <vector>

#include "scheduling/scheduler_id.hpp"

namespace courier::scheduling {

struct LegPlan {
  double distance = 0;
  double deliberation = 0;  // delta_i, seconds of path planning
  // delta_i split over the profile's segments, steepest first (segments fill in order).
  std::vector<double> segment_deliberation;
  double begin = 0;  // B_i
  double end = 0;    // E_i = B_i + T(d_i, delta_i)
  bool expected = false;
  // Planned until complete (plan-first, greedy): deliberation is the expected
  // cost of a complete plan, d * complete_at(), and the travel the fully
  // planned d * y_m; not a point on the profile curve. No segment split.
  bool until_complete = false;
};

enum class SliceKind { path, tour };

struct Slice {
  SliceKind kind = SliceKind::path;
  std::size_t leg = 0;  // index into Schedule::legs (path slices only)
  double start = 0;
  double end = 0;
};

struct Schedule {
  // The row of the scheduler table that made it (make_schedule stamps it);
  // traits(scheduler).name is its name.
  SchedulerId scheduler = SchedulerId::none;
  std::vector<LegPlan> legs;
  std::vector<Slice> processor;     // in time order, never overlapping
  double tour_improvement = 0;      // total seconds of tour improvement
  double predicted_completion = 0;  // E_k, the expected end of the last leg
  std::size_t prefix = 0;  // Pr-III: legs of the given tour planned before improving the rest
};

}  // namespace courier::scheduling
