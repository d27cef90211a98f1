// PathProfile: expected travel time of a leg as a function of the path
// planning (deliberation) time spent on it.
//
// What: the performance profile of anytime A* path planning (Boddy & Dean,
// "Solving Time-Dependent Planning Problems", section 4.1), in per-cell form:
// y(x) = expected travel seconds per cell after x deliberation seconds per
// cell, piecewise linear through breakpoints (x_0 = 0, y_0) ... (x_m, y_m),
// constant past x_m. A leg of d cells given delta seconds is expected to take
//     T(d, delta) = d * y(delta / d).
// The paper's profile {a, b, tau_pt, v} is the two-point case
// (0, b/v), (tau_pt, a/v): one slope c = (b - a) / (tau_pt v), useful
// deliberation capped at delta* = tau_pt d.
//
// Why per cell: T(g d, g delta) = g T(d, delta), so every schedule scales with
// the tour (Sched-2 relies on it: Pr-I of k equal legs is linear in their
// length).
//
// Invariants (checked on construction, std::invalid_argument naming the field
// or breakpoint index otherwise): all numbers finite; x_0 = 0 and x strictly
// increasing; y > 0 and strictly falling (a flat segment would be deliberation
// that buys nothing: drop the point); convex, i.e. slope magnitudes
// s_j = (y_{j-1} - y_j) / (x_j - x_{j-1}) non-increasing (equal slopes, i.e.
// collinear points, are allowed). A single breakpoint is a profile where
// planning never helps; the paper's form with a == b maps to it.
//
// Planning to completion is not a point on the curve: the curve is expected
// travel for a fixed deliberation, while a complete plan costs a random
// amount. complete_at() is its expected cost per cell (measured: about 3
// expansions per cell on standard worlds, far below x_m, where the heavy tail
// of slow legs has finished too); the baselines that plan until complete
// (plan-first, greedy) are predicted with it and y_m. Default: x_m, which is
// the paper's tau_pt for its form.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace courier::scheduling {

struct Breakpoint {
  double x;  // deliberation seconds per cell
  double y;  // expected travel seconds per cell
};

// The paper's parameters, kept for reporting when the profile was given so.
struct PaperParameters {
  double a;       // fully planned travel, in units of d / v
  double b;       // unplanned travel, in units of d / v
  double tau_pt;  // deliberation seconds per cell to plan a leg fully
  double speed;   // v, cells per second
};

class PathProfile {
 public:
  // The paper's profile. Requires finite a > 0, b >= a, tau_pt > 0, speed > 0.
  static PathProfile paper(double a, double b, double tau_pt, double speed);
  // The general convex form; see the invariants above.
  static PathProfile piecewise(std::vector<Breakpoint> breakpoints);

  const std::vector<Breakpoint>& breakpoints() const { return points_; }
  const std::optional<PaperParameters>& paper_parameters() const { return paper_; }

  // Number of linear segments m (0 when planning never helps).
  std::size_t segments() const { return points_.size() - 1; }
  // Segment j (0-based) spans x in [x_j, x_{j+1}]: its width and slope magnitude.
  double width(std::size_t j) const { return points_[j + 1].x - points_[j].x; }
  double slope(std::size_t j) const { return slopes_[j]; }

  // y(x), constant past the last breakpoint. Precondition: x >= 0.
  double per_cell_travel(double x) const;
  // T(d, delta) = d y(delta / d); d = 0 gives 0.
  double travel_time(double distance, double deliberation) const;
  // d * x_m: deliberation beyond this buys nothing (the paper's delta*).
  double max_useful_deliberation(double distance) const { return distance * points_.back().x; }
  double unplanned_travel(double distance) const { return distance * points_.front().y; }
  double planned_travel(double distance) const { return distance * points_.back().y; }

  // Expected deliberation seconds per cell of a plan run to completion.
  double complete_at() const { return complete_at_.value_or(points_.back().x); }
  bool has_complete_at() const { return complete_at_.has_value(); }
  double complete_deliberation(double distance) const { return distance * complete_at(); }
  // A copy with complete_at() = x. Requires finite x >= 0 (std::invalid_argument).
  PathProfile with_complete_at(double x) const;
  // The profile of a leg that has had x seconds per cell of planning already:
  // y'(u) = y(x + u), so T'(d, delta) = T(d, x d + delta). For a search
  // suspended mid-way (closed-loop rescheduling). Requires finite x >= 0.
  PathProfile after(double x) const;

 private:
  PathProfile() = default;
  std::vector<Breakpoint> points_;
  std::vector<double> slopes_;
  std::optional<PaperParameters> paper_;
  std::optional<double> complete_at_;
};

}  // namespace courier::scheduling
