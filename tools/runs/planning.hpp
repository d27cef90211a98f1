// From a scenario to a schedule: the profiles it names (or the calibrated
// default), its scheduler, its legs. Shared by `plan`, `run` and `step`.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/execution.hpp"
#include "tools/io/json.hpp"
#include "tools/scenario/profile_classes.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

// The path profile a scenario plans with: its own, or the calibrated default
// for standard worlds rescaled to the scenario's expansion cost and speed
// (for pr2 and pr3, the default measured on legs in 2-opt's improved order).
scheduling::PathProfile scenario_profile(const Scenario& s);
// The same for legs of one order, whatever the scheduler: Pr-III plans the
// prefix it keeps in the given order with the given-order profile.
scheduling::PathProfile scenario_profile(const Scenario& s, scheduling::ProfileVariant variant);

// The tour profile pr2 and pr3 plan with: the scenario's, or for grid
// scenarios (`world` is their built world; null for abstract ones) the
// calibrated model for `legs` + 1 locations, conditioned on where they are
// (the spanning trees of the tour's suffixes, tour_spanning_trees).
std::optional<scheduling::TourProfile> scenario_tour_profile(const Scenario& s, std::size_t legs,
                                                             const World* world);
// [n]: the length of the minimum spanning tree (Manhattan) of the last n of
// the tour's locations, the start first (n = 0 .. deliveries + 1).
std::vector<double> tour_spanning_trees(Cell start, const std::vector<Cell>& deliveries);

// The profiles conditioned on leg length that go with scenario_profile (its
// profile file's classes, or the built-in's), rescaled as it is; nothing for
// an inline profile or a file without classes.
std::optional<ProfileClasses> scenario_profile_classes(const Scenario& s,
                                                       scheduling::ProfileVariant variant);
// The profile of each of `legs` for the scenario's scheduler: its class's
// when the scheduler plans the given legs with a profile each (make_per_leg)
// and there are classes; empty otherwise (every leg: scenario_profile).
std::vector<scheduling::PathProfile> scenario_leg_profiles(const Scenario& s,
                                                           const std::vector<double>& legs);

// The measured spread of single legs that goes with scenario_profile (for
// prediction intervals): its profile file's, or the built-in's; null for an
// inline profile (nothing was measured).
const LegSpread* scenario_spread(const Scenario& s);
// The same for legs of `variant`: the improved-order legs' spread when the
// file has one (older files: the random-order one).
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
Prediction scenario_prediction(const Scenario& s, scheduling::Schedule schedule);

// The distances of a schedule's legs, in order.
std::vector<double> schedule_distances(const scheduling::Schedule& schedule);

// Leg distances d_i (Manhattan) of a tour from `start` through `tour`.
std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour);

// The schedule for an abstract scenario (its legs) or a grid scenario (the
// legs of its world's initial tour). Throws InputError for a missing
// tour_profile where pr2/pr3 need one, and for lambda outside its table.
// `world`: the scenario's built world (build_world(s)), or null to build it.
scheduling::Schedule plan_scenario(const Scenario& s, const World* world = nullptr);
scheduling::Schedule plan_legs(const Scenario& s, const std::vector<double>& legs,
                               const World* world);

// The re-planner the execution calls after tour improvement (Sched-1 on the
// improved tour's actual legs). The schedule itself becomes the execution's
// plan through sim/deliberation_plan.hpp.
Replanner replanner_for(const Scenario& s);
// Closed-loop schedulers (pr1-cl, ...): Sched-1 re-solved at every decision
// point with the scenario's profile; a registered scheduler's own closed
// loop (user_rescheduler.hpp); null for the others.
Rescheduler rescheduler_for(const Scenario& s);

// The schedule's object (docs/contracts.md), with its prediction interval
// (prediction_interval.hpp) when there is one.
Json schedule_json(const scheduling::Schedule& s,
                   const std::optional<std::array<double, 2>>& interval = std::nullopt);

}  // namespace courier
