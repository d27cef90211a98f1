#include "tools/runs/prediction_interval.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/rng.hpp"
#include "tools/scenario/quantile.hpp"

namespace courier {

namespace {

struct LegOutcome {
  double used = 0;    // seconds of planning (work-conserving: until complete)
  double travel = 0;  // seconds
};

// A budget of e expansions per cell, looked up once for many draws: the
// pooled expected travel per cell there and where e falls among the spread's.
struct AtBudget {
  double pooled = 0;
  LegSpread::Budget where;
};

AtBudget at_budget(const LegSpread& spread, const scheduling::PathProfile& pooled, double e,
                   double expansion_cost) {
  return {pooled.per_cell_travel(e * expansion_cost), spread.at(e)};
}

// A leg as every draw plans it: its budget when its plan is cut at its
// allotment and when it is complete, looked up once. A leg of the expected
// tour is drawn at another length each time but keeps its deliberation per
// cell, so its cut budget is the same for every draw. `at_allotment`: for a
// leg of the schedule's own tour, the travel per cell the schedule predicted
// at its allotment (on `own`).
struct PlannedLeg {
  AtBudget cut, complete;
  double at_allotment = 0;
  std::size_t cls = 0;  // its class of d in the spread
};

PlannedLeg planned_leg(const scheduling::LegPlan& leg, const LegSpread& spread, double allotted,
                       double expansion_cost, const scheduling::PathProfile& pooled,
                       const scheduling::PathProfile& own) {
  const double d = leg.distance;
  const double per_cell = d > 0 ? allotted / expansion_cost / d : 0;
  const AtBudget cut = at_budget(spread, pooled, per_cell, expansion_cost);
  const AtBudget complete = at_budget(spread, pooled, spread.budgets.back(), expansion_cost);
  const double at_allotment = leg.expected ? 0.0 : own.per_cell_travel(leg.deliberation / d);
  return {cut, complete, at_allotment, spread.class_of(d)};
}

// One drawn leg: `measured` at d cells, planned under `allotted` seconds. A
// plan complete before its allotment ends stops there and is driven as a
// complete plan (its travel is the one at full planning). The multiplier is
// relative to the pooled expected travel at the budget; a leg of the
// expected tour travels d times that, a leg of the schedule's own tour what
// the schedule predicted at its allotment, scaled to the budget it drew.
LegOutcome outcome(const scheduling::LegPlan& leg, const PlannedLeg& planned,
                   const LegSpread& spread, const LegSpread::Leg& measured, double d,
                   double allotted, double expansion_cost) {
  const double need = measured.complete * expansion_cost * d;
  if (leg.until_complete) allotted = need;
  const double used = std::min(allotted, need);
  const AtBudget& b = used >= need ? planned.complete : planned.cut;
  const double multiplier = spread.travel_at(measured, b.where);
  if (leg.expected) return {used, d * b.pooled * multiplier};
  const double predicted = leg.end - leg.begin;
  const double scale = leg.until_complete || leg.distance <= 0 || !(planned.at_allotment > 0)
                           ? 1.0
                           : b.pooled / planned.at_allotment;
  return {used, predicted * scale * multiplier};
}

}  // namespace

std::optional<CompletionDraws> completion_draws(
    const scheduling::Schedule& schedule, const LegSpread* spread, double expansion_cost,
    const scheduling::PathProfile& profile, std::span<const scheduling::PathProfile> leg_profiles,
    bool expected_use, std::span<const double> tour_residuals) {
  if (spread == nullptr || spread->empty() || schedule.legs.empty()) return std::nullopt;
  if (!leg_profiles.empty() && leg_profiles.size() != schedule.legs.size()) return std::nullopt;
  const scheduling::SchedulerTraits& traits = scheduling::traits(schedule.scheduler);
  const bool on_arrival = traits.departs_after_arrival;
  const bool everything_first = traits.plans_everything_first;
  const std::vector<scheduling::LegPlan>& legs = schedule.legs;
  const std::size_t k = legs.size();
  // Path planning starts where the schedule's first path slice does (after
  // tour improvement, or a Pr-III prefix's own planning).
  double planning_start = legs[0].begin;
  for (const scheduling::Slice& slice : schedule.processor)
    if (slice.kind == scheduling::SliceKind::path) {
      planning_start = slice.start;
      break;
    }
  std::vector<double> allotment(k);
  double expected_total = 0;  // the expected improved tour's length
  for (std::size_t i = 0; i < k; ++i) {
    allotment[i] = expected_use ? allotment_for_use(*spread, expansion_cost, legs[i].distance,
                                                    legs[i].deliberation)
                                : legs[i].deliberation;
    if (legs[i].expected) expected_total += legs[i].distance;
  }
  // The expected improved tour's legs are equal and add up to the tour
  // model's prediction; a real tour's are neither. Its length is the
  // prediction times a residual of the model, and where the spread knows
  // its legs' d, each of its legs is a measured leg of any length, scaled to
  // add up to that, planned for the expected leg's deliberation per cell
  // (Sched-1 on a per-cell profile gives real legs about the same).
  const bool unequal = expected_total > 0 && spread->has_distances();
  Rng rng(0x1b7e4a9d2c3f5e61ULL);
  std::vector<double> completion, used(k), travel_of(k), wait_sum(k, 0.0);
  completion.reserve(kIntervalDraws);
  std::vector<const LegSpread::Leg*> picked(k, nullptr);
  std::vector<PlannedLeg> planned(k);
  for (std::size_t i = 0; i < k; ++i)
    planned[i] = planned_leg(legs[i], *spread, allotment[i], expansion_cost, profile,
                             leg_profiles.empty() ? profile : leg_profiles[i]);
  for (int draw = 0; draw < kIntervalDraws; ++draw) {
    // (One uniform a draw for the residual, with or without a model's.)
    const double u = expected_total > 0 ? rng.uniform() : 0.0;
    const double residual =
        expected_total > 0 && tour_residuals.size() >= 2 ? at_quantile(tour_residuals, u) : 1.0;
    double drawn_total = 0;
    for (std::size_t i = 0; unequal && i < k; ++i)
      if (legs[i].expected) {
        picked[i] = &spread->draw_any(rng.uniform());
        drawn_total += picked[i]->distance;
      }
    // Each leg drawn from its class: the planning it needs, and its travel
    // given what it gets; a slice ends when its path is complete, and the
    // next starts at once.
    for (std::size_t i = 0; i < k; ++i) {
      const scheduling::LegPlan& leg = legs[i];
      const LegSpread::Leg& measured =
          picked[i] != nullptr ? *picked[i] : spread->draw_in(planned[i].cls, rng.uniform());
      double d =
          picked[i] != nullptr ? measured.distance * expected_total / drawn_total : leg.distance;
      if (leg.expected) d *= residual;
      const double allotted =
          leg.expected && leg.distance > 0 ? allotment[i] * d / leg.distance : allotment[i];
      const LegOutcome o = outcome(leg, planned[i], *spread, measured, d, allotted, expansion_cost);
      used[i] = o.used;
      travel_of[i] = o.travel;
    }
    // Greedy plans a leg only once the robot stands at its start; plan-first
    // departs once everything is planned.
    // Each draw's timeline by the schedulers' clock (a leg departs once the
    // robot has arrived and its planning has ended; detail/timeline.hpp).
    scheduling::detail::TimelineClock clock{.processor = planning_start, .robot = 0};
    if (everything_first) {
      double planning_end = planning_start;
      for (const double seconds : used) planning_end += seconds;
      clock.robot_waits_until(planning_end);
    }
    for (std::size_t i = 0; i < k; ++i) {
      if (on_arrival) clock.processor_waits_for_robot();
      const double arrival = i == 0 ? 0.0 : clock.robot;
      wait_sum[i] += clock.place(used[i], travel_of[i]) - arrival;
    }
    completion.push_back(clock.robot);
  }
  std::sort(completion.begin(), completion.end());
  CompletionDraws draws{
      rounded_outward(at_quantile(completion, 0.05), at_quantile(completion, 0.95)), {}};
  for (const double w : wait_sum) draws.waits.push_back(w / kIntervalDraws);
  return draws;
}

}  // namespace courier
