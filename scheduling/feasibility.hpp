// check_feasible: the contract every scheduler's output satisfies.
//
// A schedule is feasible for a profile when (tolerance 1e-9 relative to the
// completion time):
//   - 0 <= delta_i <= tau-cap (the profile's d_i x_m); segment parts sum to
//     delta_i and each fits its segment;
//   - E_i = B_i + T(d_i, delta_i); B_1 >= 0 and B_i >= E_{i-1} (waiting is
//     allowed, overlapping legs are not); predicted_completion = E_k, or the
//     end of tour improvement when that is later (a Pr-III prefix re-solved
//     with its window, run_state.hpp);
//   - the processor is never double-booked: slices are ordered, start >= 0,
//     each starts after the previous ends;
//   - the path slices of leg i sum to delta_i and all end by B_i;
//   - tour slices sum to tour_improvement, end before the first expected leg
//     begins, and precede every path slice of an expected leg (the improved
//     tour is not known before the improvement stops).
// Returns the first violation found, described, or nothing.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling {

std::optional<std::string> check_feasible(const Schedule& schedule, const PathProfile& profile);
// Pr-III plans its prefix (legs before schedule.prefix, kept in the given
// order) with the given-order profile and the rest with `profile`: the
// prefix legs are checked against `prefix_profile`.
std::optional<std::string> check_feasible(const Schedule& schedule, const PathProfile& profile,
                                          const PathProfile& prefix_profile);
// A profile per leg (a profile conditioned on the leg's length; a leg partly
// planned already): leg i is checked against leg_profiles[i].
std::optional<std::string> check_feasible(const Schedule& schedule,
                                          std::span<const PathProfile> leg_profiles);

}  // namespace courier::scheduling
