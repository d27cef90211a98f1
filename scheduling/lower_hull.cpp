#include "scheduling/lower_hull.hpp"

#include <stdexcept>
#include <utility>

namespace courier::scheduling {

std::vector<Breakpoint> lower_hull(std::span<const Breakpoint> points) {
  std::vector<Breakpoint> hull;
  for (const Breakpoint& p : points) {
    if (!hull.empty() && p.x == hull.back().x) {
      if (p.y >= hull.back().y) continue;  // above (or at) a point of its x
      hull.pop_back();
    }
    // Drop the last vertex while it is on or above the chord from the one
    // before it to p (turning clockwise or straight).
    while (hull.size() >= 2) {
      const Breakpoint& a = hull[hull.size() - 2];
      const Breakpoint& b = hull.back();
      if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  return hull;
}

std::vector<Breakpoint> falling_hull(std::span<const Breakpoint> points, FallTolerance tolerance) {
  const std::vector<Breakpoint> hull = lower_hull(points);
  std::vector<Breakpoint> falling;
  for (const Breakpoint& v : hull)
    if (falling.empty() || v.y < falling.back().y * (1 - tolerance.relative) - tolerance.absolute)
      falling.push_back(v);
  return falling;
}

std::optional<PathProfile> falling_hull_profile(std::span<const Breakpoint> points,
                                                FallTolerance tolerance) {
  try {
    return PathProfile::piecewise(falling_hull(points, tolerance));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

}  // namespace courier::scheduling
