#include "scheduling/path_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The message is built only on failure: profiles are made and rescaled many
// times a run, and formatting every number was a fifth of a trial's time.
template <class Message>
void require(bool ok, Message&& message) {
  if (!ok) throw SchedulingError(SchedulingError::Code::bad_argument, message());
}

}  // namespace

PathProfile PathProfile::paper(double a, double b, double tau_pt, double speed) {
  require(std::isfinite(speed) && speed > 0,
          [&] { return "speed: must be a finite number > 0, got " + num(speed); });
  require(std::isfinite(a) && a > 0,
          [&] { return "a: must be a finite number > 0, got " + num(a); });
  require(std::isfinite(b) && b >= a,
          [&] { return "b: must be a finite number >= a (" + num(a) + "), got " + num(b); });
  require(std::isfinite(tau_pt) && tau_pt > 0,
          [&] { return "tau_pt: must be a finite number > 0, got " + num(tau_pt); });
  std::vector<Breakpoint> points{{0.0, b / speed}};
  if (b > a) points.push_back({tau_pt, a / speed});
  PathProfile profile = piecewise(std::move(points));
  profile.paper_ = PaperParameters{a, b, tau_pt, speed};
  return profile;
}

PathProfile PathProfile::piecewise(std::vector<Breakpoint> points) {
  require(!points.empty(), [&] { return "breakpoints: need at least one point (0, y0)"; });
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto at = [i] { return "breakpoints[" + std::to_string(i) + "]"; };
    require(std::isfinite(points[i].x),
            [&] { return at() + ": x must be finite, got " + num(points[i].x); });
    require(std::isfinite(points[i].y) && points[i].y > 0,
            [&] { return at() + ": y must be a finite number > 0, got " + num(points[i].y); });
  }
  require(points[0].x == 0, [&] { return "breakpoints[0]: x must be 0, got " + num(points[0].x); });
  std::vector<double> slopes;
  for (std::size_t i = 1; i < points.size(); ++i) {
    auto at = [i] { return "breakpoints[" + std::to_string(i) + "]"; };
    require(points[i].x > points[i - 1].x, [&] {
      return at() + ": x must be greater than the previous x (" + num(points[i - 1].x) + "), got " +
             num(points[i].x);
    });
    require(points[i].y < points[i - 1].y, [&] {
      return at() + ": y must be less than the previous y (" + num(points[i - 1].y) +
             ") - the profile must fall, got " + num(points[i].y);
    });
    double s = (points[i - 1].y - points[i].y) / (points[i].x - points[i - 1].x);
    // Collinear points computed in floating point may round a hair steeper.
    if (!slopes.empty()) {
      require(s <= slopes.back() * (1 + 1e-12), [&] {
        return at() + ": not convex - slope " + num(s) + " is steeper than the previous " +
               num(slopes.back());
      });
      s = std::min(s, slopes.back());
    }
    slopes.push_back(s);
  }
  PathProfile profile;
  profile.points_ = std::move(points);
  profile.slopes_ = std::move(slopes);
  return profile;
}

PathProfile PathProfile::with_complete_at(double x) const {
  require(std::isfinite(x) && x >= 0,
          [&] { return "complete_at: must be a finite number >= 0, got " + num(x); });
  PathProfile profile = *this;
  profile.complete_at_ = x;
  return profile;
}

PathProfile PathProfile::after(double x) const {
  require(std::isfinite(x) && x >= 0,
          [&] { return "after: must be a finite number >= 0, got " + num(x); });
  PathProfile profile;
  // Breakpoints past x, shifted left by x; the slopes carry over unchanged
  // (recomputing them from nearly equal points would lose their digits).
  // A breakpoint within rounding of x is x itself.
  std::size_t j = 0;
  while (j + 1 < points_.size() && points_[j + 1].x <= x * (1 + 1e-12)) ++j;
  profile.points_.push_back({0.0, j + 1 < points_.size() ? per_cell_travel(x) : points_.back().y});
  for (std::size_t n = j; n + 1 < points_.size(); ++n) {
    profile.points_.push_back({points_[n + 1].x - x, points_[n + 1].y});
    profile.slopes_.push_back(slopes_[n]);
  }
  if (complete_at_) profile.complete_at_ = std::max(0.0, *complete_at_ - x);
  return profile;
}

double PathProfile::per_cell_travel(double x) const {
  // The segment j whose end lies beyond x: the first breakpoint after the
  // first with x < its x (a binary search: interval draws ask millions of times).
  const auto end = std::upper_bound(points_.begin() + 1, points_.end(), x,
                                    [](double v, const Breakpoint& p) { return v < p.x; });
  if (end == points_.end()) return points_.back().y;
  const auto j = static_cast<std::size_t>(end - points_.begin()) - 1;
  return points_[j].y - slopes_[j] * (x - points_[j].x);
}

double PathProfile::travel_time(double distance, double deliberation) const {
  if (distance <= 0) return 0.0;
  return distance * per_cell_travel(deliberation / distance);
}

}  // namespace courier::scheduling
