// Pr-III: plan a prefix of the given tour, improve the rest meanwhile.
//
// Model solved (Boddy & Dean 5.3; scheduling/README.md has the derivation):
// choose a prefix length i in 0..k. Legs 1..i keep their order and are
// planned first; the processor's idle time while the robot drives them,
// q = E_i - Delta_i, improves the tour l_i..l_k (start fixed at l_i,
// n = k - i + 1 locations); at l_i the rest is Pr-II with that head start:
// the robot waits for more improvement while it pays (until t*), then Pr-I of
// the k - i expected equal legs:
//   value(i) = E_i + psi(q),  psi(q) = max(0, t* - q) + alpha_{k-i} g_i(max(q, t*)).
// The split is exact for the paper's profile: the prefix deliberation that
// minimises E_i + psi(E_i - Delta_i) (latest-first for each total D; convex
// in D; closed-form candidates on each leg's range, O(i)). For a general
// convex profile the prefix gets its own Sched-1 schedule (the split is not
// optimised). i = 0 is Pr-II and i = k is Pr-I, so Pr-III is never worse in
// expectation than either. Suffix sizes without a calibrated lambda are
// skipped (never extrapolated); lambda(k + 1) must exist, as for Pr-II. Ties:
// the shortest prefix, then the least prefix deliberation.
// Complexity: O(k^2) for the paper's profile (O(k) per prefix and per suffix
// size), O(k^2 P) for a convex one.
#pragma once

#include <span>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

// Scheduler name "pr3". Schedule::prefix = i; legs after the prefix are
// expected legs when the suffix is improved. Throws std::invalid_argument for
// bad legs or when no prefix has a calibrated lambda.
Schedule pr3(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour);

}  // namespace courier::scheduling
