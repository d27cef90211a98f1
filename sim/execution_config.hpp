// ExecutionConfig: the costs and models an Execution runs with, the world's
// physics and the planner's prices, as opposed to the plan it replays.
#pragma once

#include <memory>

#include "sim/landmarks.hpp"
#include "sim/leg_metric.hpp"
#include "sim/motion_model.hpp"
#include "sim/navigator.hpp"
#include "sim/path_planner.hpp"

namespace courier {

struct ExecutionConfig {
  double speed = 1.0;            // v, cells per second on a planned path
  double expansion_cost = 0.01;  // seconds per A* expansion
  double exchange_cost = 0.05;   // seconds per 2-opt exchange (t0)
  MotionModel motion;            // unplanned travel
  NavigatorOptions navigator;
  bool carry_over = false;  // unused deliberation enlarges the next leg's allotment
  // Processor seconds a closed-loop decision at a slice its allotment
  // stopped costs (a monitoring point of pr1-dp, pr1-voc); the slice goes on after it.
  double monitoring_cost = 0;
  PathPlanner planner;  // each leg's anytime path search; empty: A* (astar_planner())
  // The world's landmark table, attached to the environment every search
  // gets (the planners that read one, sim/alt_planner.hpp); null: none.
  std::shared_ptr<const Landmarks> landmarks;
  // The distance legs are judged by (sim/leg_metric.hpp): each leg's
  // `distance`, the re-planner's and the rescheduler's legs and the
  // unplanned rest of a leg. Default: Manhattan.
  LegMetric metric;
  // The distance tour improvement's 2-opt measures the tour in
  // (sim/improved_tour.hpp): Manhattan by default, the landmark bound when
  // the scenario tours in landmark distance (tools/scenario/tour_distance.hpp).
  LegMetric tour_metric;
};

}  // namespace courier
