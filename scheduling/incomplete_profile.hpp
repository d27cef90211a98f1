// What more planning buys a leg whose search is still incomplete after some
// work: a dynamic profile (Hansen and Zilberstein), conditioned on the work
// done and on the search not being complete yet. A search still incomplete
// after w seconds is not an average leg: the legs whose plans come cheap have
// finished by then, and what is left needs more. The closed loop prices the
// search under way with it (run_state.hpp's first_profile).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

// For a leg of d cells still incomplete after `work` seconds: over the
// measured legs of d's class that needed more than that, their mean travel
// at each budget beyond it (each leg's multiplier times `pooled`, the
// profile the spread was measured against), as a convex profile from now
// (the lower hull, strictly falling: lower_hull.hpp). Nothing when fewer
// than kMinIncomplete such legs were measured, or when rounding leaves the
// hull a hair non-convex.
std::optional<PathProfile> incomplete_profile(const LegSpread& spread, const PathProfile& pooled,
                                              double expansion_cost, double d, double work);

// What incomplete_profile averages, for the measured legs of class c that
// needed more than e0 expansions per cell: those legs (in the sample's
// order) and, per budget of the spread, the sum of their travel
// multipliers. It is the same for every e0 that leaves the same legs, so a
// caller asked at many e0 (closed_loop_model.hpp) keeps it by how many are left.
struct IncompleteLegs {
  std::vector<const LegSpread::Leg*> legs;
  std::vector<double> travel_sum;  // per budget
};
IncompleteLegs incomplete_legs(const LegSpread& spread, std::size_t c, double e0);
// How many of class c's measured legs needed more than e0 (the key above).
std::size_t incomplete_count(const LegSpread& spread, std::size_t c, double e0);
// incomplete_profile from those legs (`left`: incomplete_legs(spread,
// spread.class_of(d), work / expansion_cost / d)), to the same bits.
std::optional<PathProfile> incomplete_profile(const LegSpread& spread, const PathProfile& pooled,
                                              double expansion_cost, double d, double work,
                                              const IncompleteLegs& left);

}  // namespace courier::scheduling
