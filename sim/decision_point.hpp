// DecisionPoint: what a closed-loop run knows at one of its decision points
// (an arrival, the end of a path-planning slice), and the Rescheduler that
// decides the open legs' allotments again from it.
//
// The execution (sim/execution.hpp) builds the point; how the decision is
// taken is not its business (sim/closed_loop.hpp re-solves Sched-1).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

struct DecisionPoint {
  double now = 0;
  Cell robot;   // where the robot stands
  int leg = 0;  // the leg it is on (1-based; 0 before it first departs)
  // Travel the robot has before it stands at the first open leg's start: the
  // rest of the leg it is on, then each planned leg it has not begun. Per
  // leg: cells still to go along its planned path, and the distance (the
  // execution's metric: Manhattan, or the landmark bound on maps) from where
  // that path ends to the leg's goal (0 when complete).
  struct Travel {
    int planned_cells = 0;
    int unplanned_distance = 0;
  };
  std::vector<Travel> ahead;
  std::size_t first_open = 0;  // 0-based: the first leg whose planning is not over
  double work_done = 0;        // seconds it has been planned (its slice is under way), else 0
  std::vector<double> open_distances;  // d of the open legs (the metric's), in tour order
  // The open legs keep the given order (a Pr-III prefix, or a Pr-III that
  // plans the whole tour as given); else they are the improved tour's.
  bool given_order = false;
  // Pr-III before its tour improvement: the open legs are the prefix's, the
  // plan's `window` seconds of improvement follow their planning, and the
  // plan's `rest` seconds of tour follow the later of the robot's arrival at
  // the prefix's end and the improvement's. Both 0 otherwise.
  double window = 0;
  double rest = 0;
  // Processor seconds this decision costs the search under way before it
  // goes on or stops (a monitoring point: ExecutionConfig::monitoring_cost,
  // charged either way); 0 at other decisions.
  double monitoring = 0;
};

// What the rescheduler decided at a point.
struct Decision {
  std::vector<double> allotments;  // per open leg: its total deliberation, work done included
  double predicted_completion = 0;
};
using Rescheduler = std::function<Decision(const DecisionPoint&)>;

}  // namespace courier
