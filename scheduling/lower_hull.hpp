// The lower convex hull of a profile's sample points, and its falling part:
// how a set of measured (deliberation, travel) points becomes a profile the
// schedulers accept (convex and strictly falling: path_profile.hpp's
// invariants). Calibration, a sampled user function and the leg spread's
// dynamic profiles all make their profiles this way.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

// The vertices of the lower convex hull of `points`, whose x must not
// decrease (Andrew's monotone chain, lower part), in order of x. A point on
// or above the chord of two others (collinear points too) is not a vertex;
// of points with the same x only the lowest (the first of equal ones) can be.
// O(n). Exact comparisons: the sign of a cross product, no tolerance.
std::vector<Breakpoint> lower_hull(std::span<const Breakpoint> points);

// When a hull vertex counts as falling below the last one kept:
//     y < kept.y * (1 - relative) - absolute.
// {0, 0} is exact. A tolerance skips a vertex that rounding made a hair
// lower than the one before (PathProfile then sees no flat segment).
struct FallTolerance {
  double relative = 0;
  double absolute = 0;
};

// The falling part of the lower hull of `points` (x not decreasing): its
// first vertex, then each vertex that falls below the last one kept by more
// than `tolerance`. Empty for no points.
std::vector<Breakpoint> falling_hull(std::span<const Breakpoint> points, FallTolerance tolerance);

// The profile through falling_hull(points, tolerance); nothing when
// PathProfile rejects it (rounding can leave a hull's slopes a hair
// non-convex, beyond what PathProfile clamps), or for no points.
std::optional<PathProfile> falling_hull_profile(std::span<const Breakpoint> points,
                                                FallTolerance tolerance);

}  // namespace courier::scheduling
