// A leg's profile in the planning it is expected to use, and its inverse.
// Planned "until the path is complete or the allotment x ends", a leg of d's
// class uses E[min(x, its complete plan's cost)] per cell, over the measured
// legs (leg_spread.hpp); a closed loop gets the rest of x back at once, so
// that, not x, is what the planning costs it. Sched-1 on the profile in
// expected use sets aside what the legs will use; the allotment under which
// a leg is expected to use that much is the inverse.
#pragma once

#include <span>
#include <vector>

#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

// The profile's travel at x, put at the expected use of x (the lower hull,
// strictly falling: lower_hull.hpp), complete at the expected use of
// planning until complete. `profile` unchanged when the spread has no legs
// for d.
PathProfile expected_use_profile(const LegSpread& spread, const PathProfile& profile,
                                 double expansion_cost, double d);
// The allotment (seconds) under which a leg of d cells is expected to use
// `use` seconds of planning, the inverse of expected_use_profile's mapping;
// `use` itself when the spread has no legs for d.
double allotment_for_use(const LegSpread& spread, double expansion_cost, double d, double use);
// The same from the class's complete_costs, sorted (made once by a caller
// that asks at every decision).
double allotment_for_use(std::span<const double> sorted_needs, double d, double use);
// What each measured leg of d's class needed to complete, seconds per cell,
// in the sample's order; empty without a spread.
std::vector<double> complete_costs(const LegSpread& spread, double expansion_cost, double d);

}  // namespace courier::scheduling
