#include "tools/runs/prediction_interval.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scheduling/scheduler.hpp"
#include "sim/rng.hpp"

namespace courier {

std::optional<CompletionDraws> completion_draws(
    const scheduling::Schedule& schedule, const LegSpread* spread, double expansion_cost,
    const scheduling::PathProfile& profile, std::span<const scheduling::PathProfile> leg_profiles,
    bool expected_use, std::span<const double> tour_residuals) {
  if (spread == nullptr || spread->empty() || schedule.legs.empty()) return std::nullopt;
  if (!leg_profiles.empty() && leg_profiles.size() != schedule.legs.size()) return std::nullopt;
  const scheduling::SchedulerTraits* traits = scheduling::find_scheduler(schedule.scheduler);
  const bool on_arrival = traits != nullptr && traits->departs_after_arrival;
  const bool everything_first = traits != nullptr && traits->plans_everything_first;
  const std::size_t k = schedule.legs.size();
  // Path planning starts where the schedule's first path slice does (after
  // tour improvement, or a Pr-III prefix's own planning).
  double planning_start = schedule.legs[0].begin;
  for (const scheduling::Slice& slice : schedule.processor)
    if (slice.kind == scheduling::SliceKind::path) {
      planning_start = slice.start;
      break;
    }
  const double fully_planned = spread->budgets.back();
  Rng rng(0x1b7e4a9d2c3f5e61ULL);
  std::vector<double> completion;
  completion.reserve(kIntervalDraws);
  std::vector<double> slice_end(k), travel_of(k), allotment(k), wait_sum(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    const scheduling::LegPlan& leg = schedule.legs[i];
    allotment[i] = expected_use
                       ? allotment_for_use(*spread, expansion_cost, leg.distance, leg.deliberation)
                       : leg.deliberation;
  }
  // The expected improved tour's legs are equal and add up to the tour
  // model's prediction; a real tour's are neither. Where the spread knows
  // its legs' d, each expected leg is a measured leg of any length, the
  // draw's legs scaled to add up to the prediction times the model's
  // residual.
  double expected_total = 0;
  for (const scheduling::LegPlan& leg : schedule.legs)
    if (leg.expected) expected_total += leg.distance;
  const bool unequal = expected_total > 0 && spread->has_distances();
  auto residual = [&](double u) {
    if (tour_residuals.size() < 2) return 1.0;
    const double at = u * static_cast<double>(tour_residuals.size() - 1);
    const auto lo = std::min(static_cast<std::size_t>(at), tour_residuals.size() - 2);
    return tour_residuals[lo] +
           (at - static_cast<double>(lo)) * (tour_residuals[lo + 1] - tour_residuals[lo]);
  };
  std::vector<const LegSpread::Leg*> picked(k, nullptr);
  for (int draw = 0; draw < kIntervalDraws; ++draw) {
    const double tour_scale = expected_total > 0 ? residual(rng.uniform()) : 1.0;
    double drawn_total = 0;
    if (unequal)
      for (std::size_t i = 0; i < k; ++i)
        if (schedule.legs[i].expected) {
          picked[i] = &spread->draw_any(rng.uniform());
          drawn_total += picked[i]->distance;
        }
    // Draw each leg from its class: how much planning it needs, and its
    // travel given what it gets (work-conserving: a leg's slice ends when
    // its path is complete, and the next starts at once).
    double processor = planning_start;
    for (std::size_t i = 0; i < k; ++i) {
      const scheduling::LegPlan& leg = schedule.legs[i];
      const LegSpread::Leg& measured =
          picked[i] != nullptr ? *picked[i] : spread->draw(leg.distance, rng.uniform());
      double d =
          picked[i] != nullptr ? measured.distance * expected_total / drawn_total : leg.distance;
      if (leg.expected) d *= tour_scale;
      const double need = measured.complete * expansion_cost * d;
      // A leg of the expected tour keeps its planning per cell: Sched-1 on a
      // per-cell profile gives the real legs about the same (a breakpoint).
      const double allotted = leg.until_complete                 ? need
                              : leg.expected && leg.distance > 0 ? allotment[i] * d / leg.distance
                                                                 : allotment[i];
      const double used = std::min(allotted, need);
      const double per_cell = d > 0 ? allotted / expansion_cost / d : 0;
      const double e = used >= need ? fully_planned : per_cell;
      if (leg.expected) {
        // A leg of the expected tour at its drawn length: its travel at e.
        travel_of[i] =
            d * profile.per_cell_travel(e * expansion_cost) * spread->travel_at(measured, e);
      } else {
        // The multiplier is relative to the pooled expected travel at e; the
        // schedule predicted the leg's travel at its allotment, on its own
        // profile. A plan complete before its allotment ends is driven as a
        // complete plan: its travel is the one at full planning.
        const double predicted = leg.end - leg.begin;
        const scheduling::PathProfile& own = leg_profiles.empty() ? profile : leg_profiles[i];
        const double at_allotment = own.per_cell_travel(leg.deliberation / leg.distance);
        const double scale = leg.until_complete || leg.distance <= 0 || !(at_allotment > 0)
                                 ? 1.0
                                 : profile.per_cell_travel(e * expansion_cost) / at_allotment;
        travel_of[i] = predicted * scale * spread->travel_at(measured, e);
      }
      slice_end[i] = processor + used;
      if (!on_arrival) processor = slice_end[i];
    }
    double arrival = 0;
    for (std::size_t i = 0; i < k; ++i) {
      double ready = slice_end[i];
      if (on_arrival) ready = arrival + (slice_end[i] - planning_start);
      if (everything_first && i == 0) ready = slice_end[k - 1];
      const double begin = std::max(arrival, ready);
      wait_sum[i] += begin - arrival;
      arrival = begin + travel_of[i];
    }
    completion.push_back(arrival);
  }
  std::sort(completion.begin(), completion.end());
  auto quantile = [&](double q) {
    const double at = q * static_cast<double>(completion.size() - 1);
    const auto lo = static_cast<std::size_t>(at);
    const std::size_t hi = std::min(lo + 1, completion.size() - 1);
    return completion[lo] + (at - static_cast<double>(lo)) * (completion[hi] - completion[lo]);
  };
  CompletionDraws draws{{quantile(0.05), quantile(0.95)}, {}};
  for (const double w : wait_sum) draws.waits.push_back(w / kIntervalDraws);
  return draws;
}

}  // namespace courier
