// When a leg departs: once the robot stands at its start and the leg's path
// planning has ended, B_i = max(E_{i-1}, end of its planning) (docs/model.md).
// The schedulers' timelines (detail/timeline.hpp) place legs by it, and the
// prediction interval replays each draw by it (tools/runs/prediction_interval.hpp).
#pragma once

#include <algorithm>

namespace courier::scheduling {

// The later of the robot's arrival at the leg's start and the end of the
// leg's planning.
inline double departure(double arrival, double planning_end) {
  return std::max(arrival, planning_end);
}

}  // namespace courier::scheduling
