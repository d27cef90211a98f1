#include "scheduling/sampled_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "scheduling/lower_hull.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {

PathProfile sampled_profile(const std::function<double(double)>& travel_per_cell,
                            std::span<const double> x, std::optional<double> complete_at) {
  if (x.empty() || x.front() != 0)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "profile samples: the first x must be 0");
  std::vector<Breakpoint> points;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
      throw SchedulingError(SchedulingError::Code::bad_argument,
                            "profile samples: x[" + std::to_string(i) +
                                "] must be finite and greater than the previous x");
    const double y = travel_per_cell(x[i]);
    if (!(std::isfinite(y) && y > 0))
      throw SchedulingError(
          SchedulingError::Code::bad_argument,
          "profile function: y(" + std::to_string(x[i]) + ") must be a finite number > 0");
    points.push_back({x[i], y});
  }
  // The lower convex hull's falling part, exactly (a user's function: no
  // rounding of ours to allow for).
  PathProfile profile = PathProfile::piecewise(falling_hull(points, {}));
  return complete_at ? profile.with_complete_at(*complete_at) : profile;
}

}  // namespace courier::scheduling
