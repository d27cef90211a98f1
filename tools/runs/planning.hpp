// From a scenario to a schedule: the profiles it names (or the calibrated
// default), its scheduler, its legs. Shared by `plan`, `run` and `step`.
// The scenario_* functions taking a Scenario derive one part of its model
// (ResolvedScenario, resolved_scenario.hpp, calls each once); the rest read
// the resolved value.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "scheduling/closed_loop_policy.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/execution.hpp"
#include "sim/leg_metric.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/resolved_scenario.hpp"
#include "tools/scenario/profile_classes.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

// The path profile a scenario plans legs of one order with: its own, or the
// calibrated default for standard worlds rescaled to the scenario's
// expansion cost and speed (for the improved order, pr2's and pr3's, the
// default measured on legs in 2-opt's improved order). Pr-III plans the
// prefix it keeps in the given order with the given-order profile.
scheduling::PathProfile scenario_profile(const Scenario& s, scheduling::ProfileVariant variant);

// The tour profile `scheduler` (the scenario's row) plans with: none for a
// row that keeps the given tour (the scenario's tour_profile, if any), else
// the scenario's, or for grid scenarios (`world` is their built world; null
// for abstract ones) the calibrated model for `legs` + 1 locations,
// conditioned on where they are (the spanning trees of the tour's suffixes,
// tour_spanning_trees, by `metric`, the legs' metric on that world).
std::optional<scheduling::TourProfile> scenario_tour_profile(
    const scheduling::SchedulerTraits& scheduler, const Scenario& s, std::size_t legs,
    const World* world, const LegMetric& metric = {});
// [n]: the length of the minimum spanning tree of the last n of the tour's
// locations, the start first (n = 0 .. deliveries + 1), by `metric`: the
// world's (scenario_metric.hpp), so that on a map D* (a ratio times the
// tree) is in the unit of the legs, d_L, as Sched-2's D_S is.
std::vector<double> tour_spanning_trees(Cell start, const std::vector<Cell>& deliveries,
                                        const LegMetric& metric = {});

// The profiles conditioned on leg length that go with scenario_profile (its
// profile file's classes, or the built-in's), rescaled as it is; nothing for
// an inline profile or a file without classes.
std::optional<ProfileClasses> scenario_profile_classes(const Scenario& s,
                                                       scheduling::ProfileVariant variant);
// The profile of each of `legs` for the scenario's scheduler: its class's
// when the scheduler plans the given legs with a profile each (make_per_leg)
// and there are classes; for pr2-cl and pr3-cl (make_by_length, measured
// legs) its class's in expected use, a Pr-III prefix's of the given order;
// empty otherwise (every leg: the model's profile).
std::vector<scheduling::PathProfile> scenario_leg_profiles(const ResolvedScenario& r,
                                                           const std::vector<double>& legs);

// The measured spread of single legs of `variant` that goes with
// scenario_profile (for prediction intervals): its profile file's, or the
// built-in's; null for an inline profile (nothing was measured). The
// improved-order legs' spread when the file has one (older files: the
// random-order one).
const LegSpread* scenario_spread(const Scenario& s, scheduling::ProfileVariant variant);

// What the scenario predicts for `schedule`, its scheduler's plan, when its
// spread was measured (prediction_interval.hpp): the central 90% interval of
// the completion and, where a leg departs at the later of the robot's
// arrival and its plan's end (pr1 and its closed loops), the legs re-timed by
// the waits the draws expect, which the scheduler's timeline leaves out
// (E[max] > max of expectations), so that predicted_completion estimates the
// mean completion. Each leg keeps its expected travel; the processor slices
// are the schedule's. Without a spread: the schedule as it is, no interval.
struct Prediction {
  scheduling::Schedule schedule;
  std::optional<std::array<double, 2>> interval;
};
Prediction scenario_prediction(const ResolvedScenario& r, scheduling::Schedule schedule);

// The distances of a schedule's legs, in order.
std::vector<double> schedule_distances(const scheduling::Schedule& schedule);

// Leg distances d_i of a tour from `start` through `tour`, by `metric`
// (Manhattan, or the landmark bound on maps: scenario_metric.hpp).
std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour,
                                  const LegMetric& metric = {});

// The schedule for the resolved scenario's legs (an abstract scenario's, or
// its world's initial tour's). Throws InputError for lambda outside its
// table and for a schedule whose figures overflow.
scheduling::Schedule plan_scenario(const ResolvedScenario& r);

// The re-planner the execution calls after tour improvement (Sched-1 on the
// improved tour's actual legs). The schedule itself becomes the execution's
// plan through sim/deliberation_plan.hpp.
Replanner replanner_for(const ResolvedScenario& r);
// Closed-loop schedulers (pr1-cl, ...): the one ClosedLoopRescheduler
// (sim/closed_loop.hpp) with the scenario's closed-loop models
// (scheduling/closed_loop_model.hpp) and its scheduler's policy; a
// registered scheduler's own closed loop (user_rescheduler.hpp); null for
// the others.
Rescheduler rescheduler_for(const ResolvedScenario& r);
// The built-in closed loop's policy the rescheduler asks (and the up-front
// forecast replays: closed_loop_forecast.hpp); null for other schedulers.
std::shared_ptr<const scheduling::ClosedLoopPolicy> closed_loop_policy(const ResolvedScenario& r);

// The schedule's object (docs/contracts.md), with its prediction interval
// (prediction_interval.hpp) when there is one.
Json schedule_json(const scheduling::Schedule& s,
                   const std::optional<std::array<double, 2>>& interval = std::nullopt);

}  // namespace courier
