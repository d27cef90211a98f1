// Pr-III: plan a prefix of the given tour, improve the rest meanwhile.
//
// Model solved (Boddy & Dean 5.3; scheduling/README.md has the derivation):
// choose a prefix length i in 0..k and a whole number m >= 1 of 2-opt
// exchanges. Legs 1..i keep the given order and are planned first, with the
// profile of legs in that order; then the processor improves the suffix
// l_i..l_k (start fixed at l_i, n_i = k - i + 1 locations, its own D*(n_i))
// for m exchanges, m t0 seconds, while the robot drives the prefix and, if
// it arrives first, waits at l_i; then Pr-I of the k - i expected equal legs
// with the improved-order profile:
//   value(i, m) = F_i(m t0) + alpha_{k-i} G_i(m),
//   F_i(w)  = least max(E_i, Delta_i + w) over the prefix's deliberation,
//   G_i(m)  = D*(n_i) + e^{-lambda(n_i) m} (D_S,i - D*(n_i)),
//   value(k) = Sched-1 of the whole given tour (given-order profile).
// Exact for any convex profile: F_i(w) is Sched-1's dynamic programme with
// the terminal value max(0, w - q), q the processor's idle time over the
// prefix; value(i, m) is convex in m, found by binary search. Exchanges are
// whole, as the execution runs them (floor(t / t0)). i = 0 is Pr-II in
// whole exchanges and i = k is Pr-I, so Pr-III is never worse in
// expectation than either (counted so). A suffix of one leg (nothing to
// reorder), no longer than its D*, or whose n_i has no calibrated lambda
// (never extrapolated) is not an option; lambda(k + 1) must exist, as for
// Pr-II. Ties: Pr-I, then the shortest prefix, then the fewest exchanges.
// Cost: O(k^2 P log M), P the pieces of Sched-1's DP, M the exchanges that
// could pay (about max(prefix's unplanned travel, Pr-II's t*) / t0).
#pragma once

#include <cstdint>
#include <span>

#include "scheduling/length_profiles.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

// Scheduler name "pr3". `profile` is for legs in 2-opt's improved order (the
// suffix), `given_order` for legs in the given order (the prefix, and every
// leg when the whole tour is planned as given). Schedule::prefix = i; legs
// after the prefix are expected legs; tour_improvement = m t0. The predicted
// completion is the built timeline's, at most value(i, m): the processor may
// start the suffix's planning before the robot reaches l_i. Throws
// std::invalid_argument for bad legs or an uncalibrated lambda(k + 1).
Schedule pr3(const PathProfile& profile, const PathProfile& given_order,
             std::span<const double> legs, const TourProfile& tour);
// Both orders planned with one profile.
Schedule pr3(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour);
// Each order with a profile per class of leg length (pr3-cl's, in the
// planning each class is expected to use: sched2.hpp says why). Prefix
// legs follow their classes' profiles; the suffix's equal legs the class
// of their length G(m) / (k - i), so value(i, m) is convex in m on the
// exchanges where that class holds, and each class's least minimiser is
// held in them. One class each: pr3 above, exactly.
Schedule pr3(const LengthProfiles& profiles, const LengthProfiles& given_order,
             std::span<const double> legs, const TourProfile& tour);

namespace detail {
// The decision and its model value (tests check it against an independent
// minimisation): prefix i, exchanges m (0 when i = k), value(i, m).
struct Pr3Choice {
  std::size_t prefix = 0;
  std::uint64_t exchanges = 0;
  double value = 0;
};
Pr3Choice pr3_choice(const PathProfile& profile, const PathProfile& given_order,
                     std::span<const double> legs, const TourProfile& tour);
Pr3Choice pr3_choice(const LengthProfiles& profiles, const LengthProfiles& given_order,
                     std::span<const double> legs, const TourProfile& tour);
}  // namespace detail

}  // namespace courier::scheduling
