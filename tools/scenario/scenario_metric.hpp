// The one rule for which distance a scenario's schedulers judge its legs by
// (sim/leg_metric.hpp): its schedule's legs, the replanner's and the closed
// loop's, the calibration's measured legs and so its profiles, classes and
// spread, and the prediction interval's draws.
//
// On a world read from a map file: the landmark bound d_L, whatever the
// planner (the metric is what the scheduler knows of a leg before planning
// it; the heuristic is what the planner uses), from the world's shared table
// (world_landmarks: `planning.landmarks` of them, 16 by default), so that
// alt's heuristic and the metric read one table. `planning: {landmarks: 0}`
// gives Manhattan: the model before landmarks, exactly. On a generated world
// (width, height, obstacle_density): Manhattan, the paper's model, unless
// `planning.landmarks` is given above 0.
#pragma once

#include "sim/grid.hpp"
#include "sim/leg_metric.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

// Whether the scenario's legs are judged by the landmark bound (above).
// Precondition: a grid scenario.
bool uses_landmark_metric(const Scenario& s);

// Its metric on `grid`, its world's: the shared table when
// uses_landmark_metric(s), else Manhattan.
LegMetric scenario_leg_metric(const Scenario& s, const Grid& grid);

}  // namespace courier
