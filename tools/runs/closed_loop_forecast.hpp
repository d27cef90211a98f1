// The up-front prediction of a closed loop (pr1-cl, pr2-cl, pr3-cl, pr1-dp,
// pr1-voc): the expected completion of the policy it will run and its
// central 90% interval, not its open-loop twin's.
//
// A closed loop leaves its up-front schedule at its first decision, so the
// schedule's own completion is not what it will do. Each of
// kForecastDraws draws gives every leg of the given tour one of the measured
// legs nearest its d (scheduling/leg_spread.hpp; within a class, d varies a
// leg's travel and planning per cell), with the planning it needs and its
// travel at every budget, and replays the policy on them (scheduling/policy_replay.hpp,
// the same policy object the execution asks). The legs of Pr-II's expected
// improved tour (pr2-cl, and pr3-cl with no prefix) are drawn as the
// open-loop interval draws them (prediction_interval.hpp): measured legs of
// unequal lengths scaled to the tour model's prediction times a residual;
// the first decision comes at the end of tour improvement. A Pr-III prefix
// before tour improvement is not replayed (no forecast: the interval stays
// the schedule's). The draws come from a fixed seed, so the forecast is the
// same bytes on every run and thread count.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "scheduling/closed_loop_policy.hpp"
#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier {

// Each draw is a whole replayed run, tens of Sched-1 solves (hundreds for
// pr1-dp's stopping chains): far fewer than the open-loop interval's
// kIntervalDraws. With so few, the interval is read at the order statistics
// a new draw falls between with chance 90% (the k-th of n draws is below it
// with chance k / (n + 1)), not at the sample's 5% and 95% quantiles, which
// would cover less.
inline constexpr int kForecastDraws = 48;
// A monitor's decisions re-solve the rest of the tour at every point of its
// outlook, ten times a Sched-1 loop's: the fewest draws whose order
// statistics still hold a 90% interval (the 1.05th and 19.95th of 20).
inline constexpr int kMonitorForecastDraws = 20;

struct ClosedLoopForecast {
  double completion = 0;             // the draws' mean completion
  std::array<double, 2> interval{};  // the central 90% of the draws' completions
  std::vector<double> begin, end;    // per leg, the draws' mean begin and end
};

// The forecast for `schedule`, the closed loop's up-front schedule, whose
// allotments start the run. `spread` and `pooled` as for the interval
// (completion_draws); `tour_residuals` the tour model's residual quantiles
// (empty: none). Nothing for an empty spread or schedule, or a Pr-III
// prefix before tour improvement.
std::optional<ClosedLoopForecast> closed_loop_forecast(
    const scheduling::ClosedLoopPolicy& policy, const scheduling::Schedule& schedule,
    const scheduling::LegSpread& spread, const scheduling::PathProfile& pooled,
    double expansion_cost, std::span<const double> tour_residuals = {}, int draws = kForecastDraws);

}  // namespace courier
