// Sched-2: tour improvement first, then Sched-1 on the improved tour (Pr-II).
//
// Problem (docs/model.md, "Pr-II"): the robot waits at l_0 while tour improvement
// runs for delta'; then Pr-I on the improved tour. The decision uses the
// expectation: k equal legs of length g(delta')/k (Boddy & Dean 5.2).
//
// Why it is exact: the profile is per cell, so scaling every leg by L scales
// the whole Pr-I LP, PrI(k legs of L) = L PrI(k legs of 1) = alpha D with
// D = k L, alpha = PrI(k unit legs)/k (one Sched-1 run). The expected
// completion h(t) = t + alpha (D* + e^{-lambda t/t0} (D_S - D*)) is convex;
// h'(t) = 0 gives t* = (t0/lambda) ln(alpha lambda (D_S - D*)/t0) when the
// logarithm is positive, else t* = 0. If Sched-1 on the given legs is no
// worse than h(t*) (or t* = 0), delta' = 0 and the given tour is planned.
// n for lambda(n) is k + 1 (l_0..l_k).
#pragma once

#include <span>

#include "scheduling/length_profiles.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

// alpha with PrI(k equal legs, total length D) = alpha D. Precondition: k >= 1.
double pr1_per_length(const PathProfile& profile, std::size_t k);

// The improvement time minimising t + alpha g(t) for a tour of n locations
// and initial length d_s, at least `at_least` (time already spent improving).
double best_improvement_time(const TourProfile& tour, double alpha, double d_s, std::size_t n,
                             double at_least = 0);

// Scheduler name "pr2". When it improves, the legs are the expected improved
// tour (LegPlan::expected), and tour_improvement = delta'. Throws
// std::invalid_argument for bad legs or when lambda(k + 1) is not calibrated.
Schedule sched2(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour);

// The same with a profile per class of leg length (pr2-cl's: each class's
// profile in the planning its legs are expected to use, expected_use.hpp,
// so that what the schedule sets aside is what the closed loop will use).
// The given legs follow their classes' profiles; the expected improved
// tour's k equal legs of L(t) = g(t)/k follow L(t)'s class's, so on the
// improvement times whose L(t) lies in class c, h(t) = t + alpha_c g(t) is
// convex and least at t* of alpha_c held in those times: the best of these
// over the classes is the optimum. One class (no bounds): sched2 above,
// exactly.
Schedule sched2(const LengthProfiles& profiles, std::span<const double> legs,
                const TourProfile& tour);

}  // namespace courier::scheduling
