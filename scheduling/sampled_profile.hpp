// A path profile from a function: a user's model of expected travel seconds
// per cell y(x) after x seconds of deliberation per cell (a fit, a formula,
// a table lookup), sampled at given x and turned into a profile the
// schedulers accept: the lower convex hull of the samples, cut where it stops
// falling. Sched-1's optimality needs a convex, falling profile; a function
// that is neither is replaced by the best convex under-approximation of its
// samples, which is what a profile calibrated by Monte Carlo is too.
#pragma once

#include <functional>
#include <optional>
#include <span>

#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

// `x` must start at 0 and increase; y(x) must be finite and > 0 at every
// sample. complete_at: the mean deliberation per cell of a complete plan
// (PathProfile::complete_at; default the last breakpoint's x). Throws
// std::invalid_argument naming the sample at fault.
PathProfile sampled_profile(const std::function<double(double)>& travel_per_cell,
                            std::span<const double> x,
                            std::optional<double> complete_at = std::nullopt);

}  // namespace courier::scheduling
