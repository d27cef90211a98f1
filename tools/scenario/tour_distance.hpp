// TourDistance: the distance a scenario's tours are improved and modelled in
// (`tour: {distance: manhattan | landmark}`, scenarios/README.md).
//
// 2-opt in the execution, in the improved order that calibration measures
// and in the calibration of the tour model pr2 and pr3 plan with all
// minimise one LegMetric (sim/leg_metric.hpp): Manhattan, the paper's, or
// the landmark bound over the world's shared table (sim/landmarks.hpp). On
// a map with detours they are different tours: on a maze, Manhattan pairs
// cells that a wall keeps hundreds of moves apart.
#pragma once

#include <optional>
#include <string>

#include "sim/grid.hpp"
#include "sim/leg_metric.hpp"

namespace courier {

enum class TourDistance { manhattan, landmark };

struct Scenario;

// The tour distance a scenario decides: `tour.distance` when given, else
// landmark on a world read from a map (unless `planning.landmarks: 0`) and
// Manhattan on generated worlds.
TourDistance tour_distance_of(const Scenario& s);

// The metric of that distance on a grid: Manhattan, or the landmark bound
// over the grid's shared table of `landmarks` landmarks (absent: the
// default count, sim/landmarks.hpp, world_landmarks; 0 yields Manhattan).
LegMetric tour_metric(TourDistance distance, const Grid& grid, std::optional<int> landmarks);

// The scenario's own tour metric on its world's grid.
LegMetric scenario_tour_metric(const Scenario& s, const Grid& grid);

// The tour model's lengths (D_S, D*, the spanning trees it conditions on,
// the calibrated curve) are in the schedulers' legs' distance, whatever
// distance 2-opt minimises (tools/scenario/scenario_metric.hpp): d_L on a
// map, Manhattan on a generated world. So the model predicts what the
// schedulers will measure of the tour 2-opt finds, and D* compares with the
// legs' D_S.

// "manhattan" or "landmark".
const char* tour_distance_name(TourDistance distance);

}  // namespace courier
