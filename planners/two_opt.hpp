// Best-improvement 2-opt: the tour-improvement algorithm of Boddy & Dean,
// "Solving Time-Dependent Planning Problems" (IJCAI 1989, sec. 4.2), after
// Lin & Kernighan's edge exchanges. Anytime and resumable: an AnytimeAlgorithm
// (anytime.hpp).
//
// One exchange scans ALL pairs of edges, applies the pair whose exchange
// shortens the tour most, and counts as one unit of work, so every unit costs
// about the same time for a given n (the paper's premise for its profile
// g(t) = D* + e^{-lambda t/t0} (D_S - D*)). It is O(n^2) per exchange; for
// large n use OrOpt (or_opt.hpp): neighbour lists, don't-look bits.
//
// Guarantee: the length never increases; `complete` means no exchange
// shortens the tour by more than kMinImprovement (a 2-opt local optimum).
// OPEN tours keep tour[0] in place and leave the end free; CLOSED tours keep
// tour[0] in place too (a rotation would be the same tour).
//
// The move, on a worked example. Five cities on a line, x = 0, 2, 1, 3, 4
// for cities 0..4, open tour 0 1 2 3 4 (legs 2+1+2+1 = 6). The exchange
// (i, j) = (0, 2) removes edges (t[0],t[1]) = (0,1) and (t[2],t[3]) = (2,3)
// and reverses t[1..2]:
//
//     before   0 --2-- 1 --1-- 2 --2-- 3 --1-- 4      length 6
//     after    0 --1-- 2 --1-- 1 --1-- 3 --1-- 4      length 4
//     delta  = d(0,2) + d(1,3) - d(0,1) - d(2,3) = 1 + 1 - 2 - 2 = -2
//
// An open tour also has the tail move j = n-1, which removes only
// (t[i],t[i+1]) and reverses the rest: 0 1 4 3 2 -> 0 1 2 3 4, delta =
// d(1,2) - d(1,4).
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "planners/anytime.hpp"
#include "planners/tour.hpp"

namespace courier {

template <DistanceFunction D>
class TwoOpt {
 public:
  // `initial` must be a tour of 0..d.size()-1; `d` must outlive this object.
  TwoOpt(const D& d, Tour initial, TourKind kind);

  Outcome step(std::uint64_t budget);  // at most `budget` more exchanges
  std::uint64_t work_done() const { return exchanges_; }
  Outcome outcome() const { return outcome_; }
  bool done() const { return outcome_ != Outcome::interrupted; }
  const Tour& best() const { return tour_; }  // the current tour is the best
  double best_length() const { return length_; }
  double best_cost() const { return length_; }  // AnytimeAlgorithm's name
  TourKind kind() const { return kind_; }

 private:
  struct Move {
    int i = -1, j = -1;  // reverse tour_[i+1 .. j]
    double delta = -kMinImprovement;
  };
  Move best_move() const;
  void apply(const Move& m);

  const D* d_;
  Tour tour_;
  std::vector<double> edge_;  // edge_[k] = d(t[k], t[k+1]); the last closes or is 0
  TourKind kind_;
  double length_ = 0;
  std::uint64_t exchanges_ = 0;
  Outcome outcome_ = Outcome::interrupted;
};

template <DistanceFunction D>
TwoOpt<D>::TwoOpt(const D& d, Tour initial, TourKind kind)
    : d_(&d), tour_(std::move(initial)), kind_(kind) {
  assert(is_tour(tour_, d.size()));
  const int n = static_cast<int>(tour_.size());
  edge_.assign(tour_.size(), 0.0);
  for (int k = 0; k + 1 < n; ++k) edge_[k] = d(tour_[k], tour_[k + 1]);
  if (kind_ == TourKind::closed && n > 1) edge_[n - 1] = d(tour_[n - 1], tour_[0]);
  length_ = tour_length(d, tour_, kind_);
}

template <DistanceFunction D>
Outcome TwoOpt<D>::step(std::uint64_t budget) {
  if (outcome_ == Outcome::complete) return outcome_;
  for (std::uint64_t done = 0; done < budget; ++done) {
    const Move m = best_move();
    if (m.i < 0) {
      length_ = tour_length(*d_, tour_, kind_);  // drop rounding drift
      return outcome_ = Outcome::complete;
    }
    apply(m);
  }
  return outcome_ = Outcome::interrupted;
}

// Scans every pair (i, j), i + 2 <= j, in lexicographic order; ties go to
// the first pair found. The last j is split off so the inner loop is branch-free.
template <DistanceFunction D>
typename TwoOpt<D>::Move TwoOpt<D>::best_move() const {
  const D& d = *d_;
  const int n = static_cast<int>(tour_.size());
  const bool closed = kind_ == TourKind::closed;
  Move best;
  for (int i = 0; i + 2 < n; ++i) {
    const int a = tour_[i], b = tour_[i + 1];
    const double ab = edge_[i];
    for (int j = i + 2; j + 1 < n; ++j) {
      const double delta = d(a, tour_[j]) + d(b, tour_[j + 1]) - ab - edge_[j];
      if (delta < best.delta) best = {i, j, delta};
    }
    const int j = n - 1;             // open: the free end; closed: the edge back to t[0]
    if (closed && i == 0) continue;  // would reverse t[1..n-1]: the same cycle
    const double delta =
        closed ? d(a, tour_[j]) + d(b, tour_[0]) - ab - edge_[j] : d(a, tour_[j]) - ab;
    if (delta < best.delta) best = {i, j, delta};
  }
  return best;
}

template <DistanceFunction D>
void TwoOpt<D>::apply(const Move& m) {
  const D& d = *d_;
  const int n = static_cast<int>(tour_.size());
  std::reverse(tour_.begin() + m.i + 1, tour_.begin() + m.j + 1);
  std::reverse(edge_.begin() + m.i + 1, edge_.begin() + m.j);  // inner edges
  edge_[m.i] = d(tour_[m.i], tour_[m.i + 1]);
  if (m.j + 1 < n)
    edge_[m.j] = d(tour_[m.j], tour_[m.j + 1]);
  else if (kind_ == TourKind::closed)
    edge_[m.j] = d(tour_[m.j], tour_[0]);
  length_ += m.delta;
  ++exchanges_;
}

extern template class TwoOpt<DistanceMatrix>;
extern template class TwoOpt<EuclideanPoints>;

static_assert(AnytimeAlgorithm<TwoOpt<DistanceMatrix>>);
static_assert(AnytimeAlgorithm<TwoOpt<EuclideanPoints>>);

}  // namespace courier
