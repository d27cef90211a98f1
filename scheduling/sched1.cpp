#include "scheduling/sched1.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {
namespace detail {

Schedule build(const PathProfile& profile, std::span<const double> legs,
               const std::vector<double>& delta) {
  TimelineBuilder builder(profile, SchedulerId::pr1, legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) builder.add_leg(legs[i], delta[i]);
  return builder.finish();
}

namespace {

// min over t in [0, hi] of the max of up to three lines a + b t, least
// minimiser; returns {value, t}. Convex, so the minimum is at an end or where
// two lines cross.
struct Lines {
  std::array<std::array<double, 2>, 3> line{};
  std::size_t size = 0;
  void add(double a, double b) { line[size++] = {a, b}; }
  double at(double t) const {
    double v = line[0][0] + line[0][1] * t;
    for (std::size_t n = 1; n < size; ++n) v = std::max(v, line[n][0] + line[n][1] * t);
    return v;
  }
};

std::pair<double, double> min_of_max(const Lines& lines, double hi) {
  std::array<double, 5> candidates{0.0, hi};
  std::size_t count = 2;
  for (std::size_t p = 0; p < lines.size; ++p)
    for (std::size_t q = p + 1; q < lines.size; ++q)
      if (lines.line[p][1] != lines.line[q][1]) {
        const double t =
            (lines.line[q][0] - lines.line[p][0]) / (lines.line[p][1] - lines.line[q][1]);
        if (t > 0 && t < hi) candidates[count++] = t;
      }
  double best = lines.at(0.0);
  double best_t = 0.0;
  for (std::size_t n = 1; n < count; ++n) {
    const double t = candidates[n];
    const double v = lines.at(t);
    const double tie = 1e-13 * std::max(1.0, std::abs(best));
    if (v < best - tie || (v <= best + tie && t < best_t)) best = std::min(best, v), best_t = t;
  }
  return {best, best_t};
}

}  // namespace

// E = max_i F_i with F_i = sum_{l<i} delta_l + (delta_i + T_i) + sum_{l>i} T_l.
// With one slope c and total D placed latest-first (legs after j full, leg j
// holds t, legs before j nothing) this is, on leg j's range of D,
//   max( P_1 - c C_{>j} - c t              (i < j),
//        P_j - c C_{>j} + (1 - c) t        (i = j),
//        C_{>j} + Q_j + t )                (i > j)
// where P_i = sum_{l>=i} b d_l / v, C_{>j} the caps after j and
// Q_j = max_{i>j} (P_i - C_{>i} - c C_{>=i}).
std::vector<double> two_point_deliberation(const PathProfile& profile,
                                           std::span<const double> legs) {
  assert(profile.segments() == 1);
  const std::size_t k = legs.size();
  const double c = profile.slope(0);
  std::vector<double> unplanned_suffix(k + 1, 0.0), caps_after(k + 1, 0.0);
  for (std::size_t i = k; i-- > 0;) {
    unplanned_suffix[i] = unplanned_suffix[i + 1] + profile.unplanned_travel(legs[i]);
    caps_after[i] =
        (i + 1 < k ? caps_after[i + 1] + profile.max_useful_deliberation(legs[i + 1]) : 0);
  }
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_leg = k - 1;
  double best_t = 0;
  double q = -std::numeric_limits<double>::infinity();
  for (std::size_t j = k; j-- > 0;) {  // D increasing
    const double cap = profile.max_useful_deliberation(legs[j]);
    Lines lines;
    if (j > 0) lines.add(unplanned_suffix[0] - c * caps_after[j], -c);
    lines.add(unplanned_suffix[j] - c * caps_after[j], 1 - c);
    if (j + 1 < k) lines.add(caps_after[j] + q, 1.0);
    const auto [value, t] = min_of_max(lines, cap);
    // Ties (within rounding of the optimum) keep the least D.
    if (j + 1 == k || value < best - 1e-13 * std::abs(best)) best = value, best_leg = j, best_t = t;
    q = std::max(q, unplanned_suffix[j] - caps_after[j] - c * (caps_after[j] + cap));
  }
  std::vector<double> delta(k, 0.0);
  delta[best_leg] = best_t;
  for (std::size_t i = best_leg + 1; i < k; ++i)
    delta[i] = profile.max_useful_deliberation(legs[i]);
  return delta;
}

namespace {

// A piece of lambda(S) = -f'(S), the marginal value of processor slack S.
// `leg` is the part of `len` (in r units) that is this step's own leg; within
// a piece of equal value the passed-on slack is used first (latest-first).
struct Piece {
  double len;
  double val;
  double leg;
};

void append(std::vector<Piece>& out, Piece p) {
  if (!(p.len > 0)) return;
  if (!out.empty() && out.back().val == p.val) {
    out.back().len += p.len;
    out.back().leg += p.leg;
  } else {
    out.push_back(p);
  }
}

struct Step {
  double clamp_end = 0;     // S_c: below it the leg takes all slack (delta = S)
  std::vector<Piece> tail;  // lambda beyond S_c, with the leg's share marked
};

// One backward step: lambda_i from lambda_{i+1} (`next`) for a leg of d cells.
//   f_i(S) = min_{delta <= min(S, cap)} T(delta) + f_{i+1}(S - delta + T(delta)).
// In r = delta + saving(delta), the leg's value is concave with slopes
// s/(1+s), so without the bound delta <= S the minimum is an infimal
// convolution: the two slope lists merged. The bound binds exactly on an
// initial interval [0, S_c], where delta = S and lambda_i(S) = s (1 - lambda_{i+1}(T(S))).
Step backward_step(const PathProfile& profile, double d, const std::vector<Piece>& next,
                   std::vector<Piece>& lambda) {
  Step step;
  lambda.clear();
  const std::size_t m = profile.segments();
  const std::size_t n = next.size();
  if (d <= 0) {
    for (const Piece& p : next) append(step.tail, {p.len, p.val, 0});
    lambda = step.tail;
    return step;
  }
  // A leg planning cannot shorten (m = 0) passes on its travel as slack:
  // lambda_i(S) = lambda_{i+1}(S + T), the general step with no segments.
  std::vector<double> start(n + 1, 0.0);
  for (std::size_t p = 0; p < n; ++p) start[p + 1] = start[p] + next[p].len;
  double u = profile.unplanned_travel(d);  // slack passed on while delta = S: u = T(S)
  // p: the piece with start[p] < u <= start[p+1], or n when u is beyond them all.
  std::size_t p = 0;
  while (p < n && start[p + 1] < u) ++p;
  std::size_t seg = 0;
  double rem = m > 0 ? d * profile.width(0) : 0;
  double s_total = 0;
  while (seg < m) {
    const double s = profile.slope(seg);
    const double lam = p < n ? next[p].val : 0.0;
    if (s / (1 + s) <= lam) break;
    const double lower = p < n ? start[p] : start[n];
    const double by_piece = (u - lower) / s;
    const double len = std::min(rem, by_piece);
    append(lambda, {len, s * (1 - lam), 0});
    s_total += len;
    if (by_piece <= rem) {
      u = lower;
      if (p > 0) --p;  // from n (beyond) to the last piece, or to the one below
      rem -= len;
    } else {
      u -= s * len;
      rem = 0;
    }
    if (rem <= 0) {
      ++seg;
      if (seg < m) rem = d * profile.width(seg);
    }
  }
  step.clamp_end = s_total;
  // Merge the remaining slack pieces (u onward) with the leg's remaining pieces.
  std::vector<Piece> rest;
  if (p < n) {
    rest.push_back({start[p + 1] - u, next[p].val, 0});
    for (std::size_t q = p + 1; q < n; ++q) rest.push_back({next[q].len, next[q].val, 0});
  }
  std::size_t a = 0;
  while (a < rest.size() || seg < m) {
    const double leg_val = seg < m ? profile.slope(seg) / (1 + profile.slope(seg)) : -1;
    if (a < rest.size() && rest[a].val >= leg_val) {
      append(step.tail, rest[a++]);
    } else {
      const double r = rem * (1 + profile.slope(seg));
      append(step.tail, {r, leg_val, r});
      ++seg;
      if (seg < m) rem = d * profile.width(seg);
    }
  }
  for (const Piece& q : step.tail) append(lambda, {q.len, q.val, 0});
  return step;
}

// delta = from + the deliberation whose r = delta + saving is `r`, filling
// segments in order from delta = from.
double delta_for_r(const PathProfile& profile, double d, double from, double r) {
  double delta = from;
  double filled = 0;
  for (std::size_t j = 0; j < profile.segments() && r > 0; ++j) {
    const double room = d * profile.width(j);
    const double free = std::max(0.0, std::min(room, filled + room - from));
    filled += room;
    if (free <= 0) continue;
    const double take = std::min(free, r / (1 + profile.slope(j)));
    delta += take;
    r -= take * (1 + profile.slope(j));
  }
  return delta;
}

}  // namespace

// The backward pass over legs [from, k): steps[i] for each, and `next`
// from the marginal value after leg k - 1 (the terminal value) to the one
// before leg `from`. `profile_of(i)`: leg i's profile.
template <typename ProfileOf>
void backward_pass(const ProfileOf& profile_of, std::span<const double> legs, std::size_t from,
                   std::vector<Step>& steps, std::vector<Piece>& next) {
  std::vector<Piece> lambda;
  for (std::size_t i = legs.size(); i-- > from;) {
    steps[i] = backward_step(profile_of(i), legs[i], next, lambda);
    std::swap(next, lambda);
  }
}

// The forward pass over k legs from the marginal value before the first
// (`lambda0`): each leg's delta. `distance_of(i)`, `step_of(i)`: leg i's d
// and backward step.
template <typename ProfileOf, typename DistanceOf, typename StepOf>
std::vector<double> forward_pass(std::size_t k, const ProfileOf& profile_of,
                                 const DistanceOf& distance_of, const StepOf& step_of,
                                 const std::vector<Piece>& lambda0) {
  // Wait while slack is worth more than the second it costs (ties: no wait).
  double slack = 0;
  for (const Piece& p : lambda0)
    if (p.val > 1) slack += p.len;
  std::vector<double> delta(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    const PathProfile& profile = profile_of(i);
    const double d = distance_of(i);
    const Step& st = step_of(i);
    double x;
    if (slack <= st.clamp_end) {
      x = slack;
    } else {
      double pos = slack - st.clamp_end;
      double r_leg = 0;
      for (const Piece& p : st.tail) {
        if (pos <= 0) break;
        pos -= std::min(pos, p.len - p.leg);
        const double take = std::min(pos, p.leg);
        pos -= take;
        r_leg += take;
      }
      x = delta_for_r(profile, d, st.clamp_end, r_leg);
    }
    x = std::max(0.0, std::min({x, slack, profile.max_useful_deliberation(d)}));
    delta[i] = x;
    slack = slack - x + profile.travel_time(d, x);
  }
  return delta;
}

// Terminal value max(0, window - S): each second of final slack short of
// the window is a second less waiting at the end.
std::vector<Piece> terminal(double window) {
  std::vector<Piece> next;
  if (window > 0) next.push_back({window, 1.0, 0});
  return next;
}

template <typename ProfileOf>
std::vector<double> convex_deliberation(const ProfileOf& profile_of, std::span<const double> legs,
                                        double window = 0) {
  const std::size_t k = legs.size();
  std::vector<Step> steps(k);
  std::vector<Piece> next = terminal(window);
  backward_pass(profile_of, legs, 0, steps, next);
  return forward_pass(
      k, profile_of, [&](std::size_t i) { return legs[i]; },
      [&](std::size_t i) -> const Step& { return steps[i]; }, next);
}

std::vector<double> convex_deliberation(const PathProfile& profile, std::span<const double> legs,
                                        double window = 0) {
  return convex_deliberation([&](std::size_t) -> const PathProfile& { return profile; }, legs,
                             window);
}

Schedule sched1_two_point(const PathProfile& profile, std::span<const double> legs) {
  return build(profile, legs, two_point_deliberation(profile, legs));
}

Schedule sched1_convex(const PathProfile& profile, std::span<const double> legs) {
  return build(profile, legs, convex_deliberation(profile, legs));
}

std::vector<double> sched1_deliberation(const PathProfile& profile, std::span<const double> legs) {
  return profile.segments() == 1 ? two_point_deliberation(profile, legs)
                                 : convex_deliberation(profile, legs);
}

std::vector<double> sched1_deliberation(const PathProfile& profile, std::span<const double> legs,
                                        double window) {
  return window > 0 ? convex_deliberation(profile, legs, window)
                    : sched1_deliberation(profile, legs);
}

std::vector<double> sched1_deliberation(std::span<const PathProfile> profiles,
                                        std::span<const double> legs, double window) {
  if (profiles.size() != legs.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "Sched-1: " + std::to_string(profiles.size()) + " profiles for " +
                              std::to_string(legs.size()) + " legs");
  return convex_deliberation([&](std::size_t i) -> const PathProfile& { return profiles[i]; }, legs,
                             window);
}

std::vector<double> sched1_deliberation(std::span<const PathProfile* const> profiles,
                                        std::span<const double> legs, double window) {
  if (profiles.size() != legs.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "Sched-1: " + std::to_string(profiles.size()) + " profiles for " +
                              std::to_string(legs.size()) + " legs");
  return convex_deliberation([&](std::size_t i) -> const PathProfile& { return *profiles[i]; },
                             legs, window);
}

struct Sched1Tail::Backward {
  std::vector<Step> steps;
  std::vector<Piece> lambda;  // before the tail's first leg
};

Sched1Tail::Sched1Tail(std::vector<const PathProfile*> profiles, std::vector<double> legs,
                       double window)
    : profiles_(std::move(profiles)),
      legs_(std::move(legs)),
      solved_(std::make_unique<Backward>()) {
  if (profiles_.size() != legs_.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "Sched-1: " + std::to_string(profiles_.size()) + " profiles for " +
                              std::to_string(legs_.size()) + " legs");
  solved_->steps.resize(legs_.size());
  solved_->lambda = terminal(window);
  backward_pass([&](std::size_t i) -> const PathProfile& { return *profiles_[i]; }, legs_, 0,
                solved_->steps, solved_->lambda);
}

Sched1Tail::~Sched1Tail() = default;

std::vector<double> Sched1Tail::deliberation(const PathProfile* head, double distance) const {
  const std::size_t k = legs_.size();
  auto profile_of = [&](std::size_t i) -> const PathProfile& { return *profiles_[i]; };
  auto distance_of = [&](std::size_t i) { return legs_[i]; };
  auto step_of = [&](std::size_t i) -> const Step& { return solved_->steps[i]; };
  if (!head) return forward_pass(k, profile_of, distance_of, step_of, solved_->lambda);
  std::vector<Piece> lambda;
  const Step first = backward_step(*head, distance, solved_->lambda, lambda);
  return forward_pass(
      k + 1,
      [&](std::size_t i) -> const PathProfile& { return i == 0 ? *head : profile_of(i - 1); },
      [&](std::size_t i) { return i == 0 ? distance : distance_of(i - 1); },
      [&](std::size_t i) -> const Step& { return i == 0 ? first : step_of(i - 1); }, lambda);
}

Sched1Outcome sched1_outcome(const PathProfile& profile, std::span<const double> legs) {
  const std::vector<double> delta = sched1_deliberation(profile, legs);
  Sched1Outcome out;
  for (std::size_t i = 0; i < legs.size(); ++i) {  // the TimelineBuilder's recurrence
    out.deliberation += delta[i];
    out.completion =
        std::max(out.completion, out.deliberation) + profile.travel_time(legs[i], delta[i]);
  }
  return out;
}

}  // namespace detail

Schedule sched1(const PathProfile& profile, std::span<const double> legs) {
  detail::validate_legs(legs);
  return detail::build(profile, legs, detail::sched1_deliberation(profile, legs));
}

Schedule sched1(std::span<const PathProfile> profiles, std::span<const double> legs) {
  detail::validate_legs(legs);
  const std::vector<double> delta = detail::sched1_deliberation(profiles, legs);
  detail::TimelineBuilder builder(profiles[0], SchedulerId::pr1, legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    builder.use_profile(profiles[i]);
    builder.add_leg(legs[i], delta[i]);
  }
  return builder.finish();
}

}  // namespace courier::scheduling
