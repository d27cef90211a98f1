// The central 90% interval of a schedule's completion time, and the waits
// the schedule's timeline leaves out.
//
// The schedule predicts each leg's expected travel; single legs spread
// around it as calibration measured (scheduling/leg_spread.hpp). The
// interval resamples that spread: each of kDraws draws gives every leg a
// travel of (predicted travel) x (a multiplier drawn for its length and its
// deliberation per cell), replays the schedule's timeline (a leg starts when
// the robot has arrived and its planning has ended; greedy plans only on
// arrival), and takes the 5% and 95% quantiles of the completions. The draws
// come from a fixed seed, so the interval is the same bytes on every run.
//
// The draws also give each leg's expected wait: where a leg departs at the
// later of two uncertain times (the robot's arrival and its plan's end),
// E[max] exceeds the max of the expectations that the schedule's own
// timeline uses (Jensen), so a schedule that plans each leg for exactly the
// previous leg's expected travel predicts no wait, while the robot waits
// whenever that leg comes in short.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "tools/scenario/leg_spread.hpp"

namespace courier {

inline constexpr int kIntervalDraws = 2000;

struct CompletionDraws {
  std::array<double, 2> interval;  // the central 90% of the draws' completions
  // Per leg, the draws' mean wait before it: from the robot's arrival at the
  // leg's start (time 0 for the first leg) to its departure.
  std::vector<double> waits;
};

// `expansion_cost` converts deliberation seconds to expansions (the spread's
// budgets); `profile` is the pooled one the spread was measured against, and
// the schedule's unless `leg_profiles` gives each leg's (conditioned on its
// length). A leg whose plan completes early travels as planned to
// completion. `expected_use`: the schedule's deliberation is what each leg is
// expected to use (a closed loop's, leg_spread.hpp), and a leg is planned
// under allotment_for_use's allotment. The legs of an expected improved tour
// (pr2, pr3: equal legs adding up to the tour model's prediction) are drawn
// as a real tour's: measured legs of unequal lengths (where the spread knows
// its legs' d), scaled to add up to that prediction times a residual of the
// tour model drawn from `tour_residuals` (its quantiles; empty: none), each
// planned for the expected leg's deliberation per cell. Null
// spread or an empty schedule: no interval.
std::optional<CompletionDraws> completion_draws(
    const scheduling::Schedule& schedule, const LegSpread* spread, double expansion_cost,
    const scheduling::PathProfile& profile,
    std::span<const scheduling::PathProfile> leg_profiles = {}, bool expected_use = false,
    std::span<const double> tour_residuals = {});

}  // namespace courier
