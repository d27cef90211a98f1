// Sched-1: the optimal deliberation schedule for Pr-I (a fixed tour).
//
// Problem (docs/model.md, "Pr-I"): legs d_1..d_k driven in order; choose path
// planning delta_i in [0, d_i x_m]; one processor, planning for leg i done
// before leg i begins; minimise the expected end E_k. With a convex piecewise
// linear profile this is the LP of docs/model.md with one variable per segment.
//
// Guarantee: the exact LP optimum (up to floating-point rounding), with the
// tie rule: least initial wait, then deliberation as late as possible
// (latest-first). Proofs in scheduling/README.md.
//   - two-point (paper's) profile: O(k). Latest-first for a given total
//     deliberation D minimises every prefix sum at once, so the completion is
//     a convex function of D alone, max of three lines on each leg's range;
//     one backward scan finds its least minimiser.
//   - general convex profile: O(k P), P the pieces of the marginal value of
//     processor slack (small in practice). Exact dynamic programme over the
//     slack S available before each leg: f_i(S) = min sum of later travel is
//     convex piecewise linear; each step is a clamped part plus a merge of
//     sorted slopes.
// Source: Boddy & Dean, "Solving Time-Dependent Planning Problems" (IJCAI
// 1989), Fig. 3 and section 5.1; the seed's Sched-1 as OCR'd is infeasible
// (see tests/scheduling/scheduler_test.cpp).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling {

// Scheduler name "pr1". Throws std::invalid_argument for empty, negative or
// non-finite legs.
Schedule sched1(const PathProfile& profile, std::span<const double> legs);
// Heterogeneous legs: leg i follows profiles[i] (a profile conditioned on the
// leg, or a leg already partly planned: PathProfile::after). Exact by the
// general convex programme, whatever the profiles' segments. Also throws
// when the two spans differ in length.
Schedule sched1(std::span<const PathProfile> profiles, std::span<const double> legs);

namespace detail {
// The two algorithms, exposed so tests can run each on any profile they fit.
Schedule sched1_two_point(const PathProfile& profile,
                          std::span<const double> legs);  // segments() == 1
Schedule sched1_convex(const PathProfile& profile, std::span<const double> legs);
// The optimal delta_i (legs validated by the caller), and the schedule's
// completion and total deliberation without building it (Pr-III's inner loop).
std::vector<double> sched1_deliberation(const PathProfile& profile, std::span<const double> legs);
// The same DP with a terminal value: the delta_i minimising
//   max(E_k, Delta_k + window) = E_k + max(0, window - q),  q = E_k - Delta_k,
// the legs' end or, if later, the end of `window` more seconds of processor
// work after their planning (Pr-III: the prefix, then its tour improvement,
// which the robot waits for at l_k). Exact for any convex profile: the final
// slack q is worth one second a second below `window`, nothing above it.
// window = 0 is Sched-1.
std::vector<double> sched1_deliberation(const PathProfile& profile, std::span<const double> legs,
                                        double window);
Schedule build(const PathProfile& profile, std::span<const double> legs,
               const std::vector<double>& delta);
struct Sched1Outcome {
  double completion = 0;
  double deliberation = 0;
};
// Per-leg profiles (legs validated by the caller), with a terminal window as
// above (0: none).
std::vector<double> sched1_deliberation(std::span<const PathProfile> profiles,
                                        std::span<const double> legs, double window = 0);
// The same with the profiles by address (the closed loop's live in its
// model: a decision copies none).
std::vector<double> sched1_deliberation(std::span<const PathProfile* const> profiles,
                                        std::span<const double> legs, double window = 0);
// Sched-1 for many problems that share all legs but a first one (a
// monitor's stopping chain: the robot's remaining travel, then the same
// open legs, at every point of its outlook). The DP runs backward from the
// last leg, so the shared legs' part is solved once; each problem then
// costs one step and the forward pass, with the same arithmetic as
// sched1_deliberation on the whole list.
class Sched1Tail {
 public:
  // The shared legs and their profiles (not owned: they must outlive this).
  Sched1Tail(std::vector<const PathProfile*> profiles, std::vector<double> legs, double window);
  ~Sched1Tail();
  Sched1Tail(const Sched1Tail&) = delete;
  Sched1Tail& operator=(const Sched1Tail&) = delete;
  // sched1_deliberation of a leg of `distance` following `head`, then the
  // shared legs; of the shared legs alone when `head` is null.
  std::vector<double> deliberation(const PathProfile* head, double distance) const;

 private:
  struct Backward;
  std::vector<const PathProfile*> profiles_;
  std::vector<double> legs_;
  std::unique_ptr<Backward> solved_;
};
Sched1Outcome sched1_outcome(const PathProfile& profile, std::span<const double> legs);
}  // namespace detail

}  // namespace courier::scheduling
