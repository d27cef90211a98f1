#include "scheduling/sampled_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace courier::scheduling {

PathProfile sampled_profile(const std::function<double(double)>& travel_per_cell,
                            std::span<const double> x, std::optional<double> complete_at) {
  if (x.empty() || x.front() != 0)
    throw std::invalid_argument("profile samples: the first x must be 0");
  std::vector<Breakpoint> points;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
      throw std::invalid_argument("profile samples: x[" + std::to_string(i) +
                                  "] must be finite and greater than the previous x");
    const double y = travel_per_cell(x[i]);
    if (!(std::isfinite(y) && y > 0))
      throw std::invalid_argument("profile function: y(" + std::to_string(x[i]) +
                                  ") must be a finite number > 0");
    points.push_back({x[i], y});
  }
  // Lower convex hull (Andrew's monotone chain), then its falling part.
  std::vector<Breakpoint> hull;
  for (const Breakpoint& p : points) {
    while (hull.size() >= 2) {
      const Breakpoint& a = hull[hull.size() - 2];
      const Breakpoint& b = hull.back();
      if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  std::vector<Breakpoint> falling{hull.front()};
  for (std::size_t i = 1; i < hull.size(); ++i)
    if (hull[i].y < falling.back().y) falling.push_back(hull[i]);
  PathProfile profile = PathProfile::piecewise(std::move(falling));
  return complete_at ? profile.with_complete_at(*complete_at) : profile;
}

}  // namespace courier::scheduling
