// ImprovedTour: an open tour of cells improved by 2-opt over a LegMetric,
// the distance the robot's tours are judged by before any path is planned
// (Manhattan on standard worlds; the landmark bound on maps, where a wall
// between two cells close by Manhattan makes them far apart).
//
// Why one function: the execution's tour improvement (sim/execution.cpp)
// and the calibration of the improved order and of the tour model
// (tools/experiments/calibration.cpp) must improve tours alike, or the
// profiles describe tours the robot never drives.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planners/tour.hpp"
#include "sim/grid.hpp"
#include "sim/leg_metric.hpp"

namespace courier {

// The metric's distances between the cells, city i being cells[i].
DistanceMatrix tour_distances(std::span<const Cell> cells, const LegMetric& metric);

struct ImprovedTour {
  std::vector<Cell> order;  // the cells after `origin`, in the improved order
  std::uint64_t exchanges = 0;
  bool local_optimum = false;  // 2-opt stopped because no exchange shortens it
};

// 2-opt (planners/two_opt.hpp) for at most `budget` exchanges over the open
// tour origin, cells[0], cells[1], ... (origin fixed, the end free).
ImprovedTour improved_tour(Cell origin, std::span<const Cell> cells, const LegMetric& metric,
                           std::uint64_t budget);

}  // namespace courier
