// DeliberationPlan: what an Execution replays, one allotment per leg and the
// tour improvement, with the times the scheduler predicted for them.
// sim/deliberation_plan.hpp makes one from a scheduler's Schedule.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "scheduling/scheduler_id.hpp"

namespace courier {

inline constexpr double kUntilComplete = std::numeric_limits<double>::infinity();

// What a scheduler decided for one leg.
struct LegAllotment {
  double deliberation = 0;  // processor seconds; kUntilComplete: plan the path fully
  double predicted_begin = 0;
  double predicted_end = 0;
  // Start this leg's deliberation only once the robot stands at the leg's
  // start (the `greedy` baseline: no overlap of planning and motion).
  bool after_arrival = false;
};

struct DeliberationPlan {
  scheduling::SchedulerId scheduler = scheduling::SchedulerId::none;  // the row that planned it
  // Seconds of 2-opt over the deliveries after the first `prefix` legs
  // (start fixed at l_prefix), run once the prefix legs' slices are done:
  // Pr-II has prefix 0, Pr-III a prefix planned first.
  double tour_improvement = 0;
  std::size_t prefix = 0;
  // When the schedule predicts tour improvement to end (its last tour slice).
  double predicted_improvement_end = 0;
  // One per leg; past the prefix of an improving plan they are predictions
  // for the expected improved tour, replaced by the Replanner's.
  std::vector<LegAllotment> legs;
  double predicted_completion = 0;
  // The robot stays at l_0 until every leg's deliberation has ended (the
  // plan-first baseline).
  bool plan_all_first = false;
};

// Plans the legs after the prefix as they stand after tour improvement (leg
// distances d_ij, Manhattan); times are relative to the end of tour
// improvement. Called only when tour_improvement > 0.
using Replanner = std::function<DeliberationPlan(const std::vector<double>& leg_distances)>;

}  // namespace courier
