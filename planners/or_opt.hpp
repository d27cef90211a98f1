// Local search for large tours over neighbour lists with don't-look bits:
// 2-opt, Or-opt (segments of 1..3 cities moved, either way round) and,
// optionally, the sequential 3-opt moves of Lin & Kernighan's depth 3
// (Bentley 1992, "Fast algorithms for geometric TSP"; Johnson & McGeoch 1997,
// "The TSP: a case study in local optimization"; Or 1976). Anytime and
// resumable: an AnytimeAlgorithm (anytime.hpp).
//
// Unlike TwoOpt (two_opt.hpp, the paper's best improvement over all pairs),
// a city `a` only looks at its k nearest neighbours c, and only while the new
// edge (a, c) is shorter than the one it replaces; cities whose surroundings
// have not changed since they last failed are not looked at again (a FIFO of
// "awake" cities, all awake at first). From each awake city the best move
// among its candidates is applied; a unit of work is one applied move, and
// its cost varies. Guarantee: the length never increases; `complete` means no
// city is awake: a local optimum of the neighbour-list-restricted moves, not
// of full 2-opt. Start it from greedy_tour (tour.hpp): on random uniform
// points, greedy + all moves ends about 2-4% above the optimum, greedy +
// 2-opt alone about 6-7% (tools/benchmarks/tour_bench.cpp).
//
// Representation: a city array and its inverse; a 2-opt move reverses the
// shorter side of the cycle, and Or-opt is done as two or three 2-opt moves:
//     p a..e x ... u v  ->  p u ... x e..a v  ->  p x ... u e..a v
//                       ->  p x ... u a..e v     (only if a goes next to u)
// An OPEN tour (start fixed, end free) is a cycle over n+1 nodes: a sentinel
// END at distance 0 from every city, and the edge (END, start) never removed.
//
// The Or-opt move, on a worked example. Five cities on a line, x = 0, 3, 1,
// 2, 4 for cities 0..4; open tour 0 1 2 3 4 (legs 3+2+1+2 = 8). Move the
// segment [1] from between 0 and 2 to between 3 and 4:
//
//     before   0 --3-- 1 --2-- 2 --1-- 3 --2-- 4      length 8
//     after    0 --1-- 2 --1-- 3 --1-- 1 --1-- 4      length 4
//     removal gain   d(0,1) + d(1,2) - d(0,2) = 3 + 2 - 1 = 4
//     insertion cost d(3,1) + d(1,4) - d(3,4) = 1 + 1 - 2 = 0, delta = -4
//
// Segments of 1..3 cities are moved, either way round, next to a neighbour
// of either end.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "planners/anytime.hpp"
#include "planners/tour.hpp"

namespace courier {

template <DistanceFunction D>
class OrOpt {
 public:
  struct Options {
    int neighbours = 10;          // k of the neighbour lists
    bool segment_moves = true;    // Or-opt moves of 1..3 cities
    bool three_opt_moves = true;  // sequential 3-opt moves (depth 3 of Lin-Kernighan)
  };

  // `initial` must be a tour of 0..d.size()-1; `d` must outlive this object.
  // The neighbour lists are built here (O(n^2)) unless passed in, e.g. when
  // they also built the initial tour (greedy_tour); then options.neighbours
  // is not used.
  OrOpt(const D& d, Tour initial, TourKind kind, Options options = Options{})
      : OrOpt(d, NeighbourLists(d, options.neighbours), std::move(initial), kind, options) {}
  OrOpt(const D& d, NeighbourLists near, Tour initial, TourKind kind, Options options = Options{});

  Outcome step(std::uint64_t budget);  // at most `budget` more applied moves
  std::uint64_t work_done() const { return moves_; }
  Outcome outcome() const { return outcome_; }
  bool done() const { return outcome_ != Outcome::interrupted; }
  Tour best() const;  // the current tour, from the same first city
  double best_length() const { return length_; }
  double best_cost() const { return length_; }  // AnytimeAlgorithm's name

 private:
  enum class MoveKind { none, two_opt, chain, split_next, split_prev, segment };
  // An edge exchange (kinds two_opt, chain, split_next, split_prev), in the
  // letters of improve_exchange: remove (a,b) and (c,e), add (a,c); two_opt
  // then adds (b,e), the 3-opt kinds remove (f,g) and add (e,f) and (g,b).
  struct Exchange {
    int a = 0;  // the awake city the move was found from
    int b = 0;  // a's tour neighbour: (a,b) is removed
    int c = 0;  // a candidate near a: (a,c) is added
    int e = 0;  // c's tour neighbour: (c,e) is removed
    int f = 0;  // 3-opt kinds: a candidate near e, (e,f) is added
    int g = 0;  // 3-opt kinds: f's tour neighbour, (f,g) is removed
  };
  // An Or-opt move (kind segment): the 1..3 cities first..last leave their
  // place and go into the edge (first_neighbour, last_neighbour), `first`
  // next to first_neighbour and `last` next to last_neighbour.
  struct Segment {
    int first = 0;        // the awake city the move was found from
    int last = 0;         // the other end (== first for one city)
    bool forward = true;  // first..last runs forward along the tour
    int first_neighbour = 0;
    int last_neighbour = 0;
  };
  struct Move {
    MoveKind kind = MoveKind::none;
    double delta = -kMinImprovement;  // change of the tour's length; only a smaller one is taken
    Exchange exchange{};              // kinds two_opt .. split_prev
    Segment segment{};                // kind segment
  };

  double dist(int i, int j) const { return i == end_ || j == end_ ? 0.0 : (*d_)(i, j); }
  int succ(int c) const { return tour_[pos_[c] + 1 == size() ? 0 : pos_[c] + 1]; }
  int pred(int c) const { return tour_[pos_[c] == 0 ? size() - 1 : pos_[c] - 1]; }
  int next(int c, bool forward) const { return forward ? succ(c) : pred(c); }
  int size() const { return static_cast<int>(tour_.size()); }
  bool between(int x, int y, int z) const {  // y on the forward path x..z
    const int n = size();
    return (pos_[y] - pos_[x] + n) % n <= (pos_[z] - pos_[x] + n) % n;
  }
  bool fixed(int x, int y) const {  // the open tour's (END, start) edge
    return (x == end_ && y == first_) || (x == first_ && y == end_);
  }

  void improve_exchange(int a, Move& best) const;
  void improve_segment(int a, Move& best) const;
  void apply(const Move& m);
  void exchange(int a, int b, int c, int e);  // (a,b),(c,e) -> (a,c),(b,e)
  void reverse_path(int from, int to);        // forward path from..to
  void wake(int c);

  const D* d_;
  NeighbourLists near_;
  Options options_;
  TourKind kind_;
  int first_;     // tour[0] of the initial tour
  int end_ = -1;  // the sentinel of an open tour, n; -1 when closed
  std::vector<int> tour_, pos_;
  std::deque<int> awake_;
  std::vector<bool> is_awake_;
  double length_ = 0;
  std::uint64_t moves_ = 0;
  Outcome outcome_ = Outcome::interrupted;
};

template <DistanceFunction D>
OrOpt<D>::OrOpt(const D& d, NeighbourLists near, Tour initial, TourKind kind, Options options)
    : d_(&d), near_(std::move(near)), options_(options), kind_(kind) {
  assert(is_tour(initial, d.size()) && !initial.empty());
  const int n = d.size();
  first_ = initial[0];
  length_ = tour_length(d, initial, kind);
  tour_ = std::move(initial);
  if (kind == TourKind::open) tour_.push_back(end_ = n);
  pos_.assign(tour_.size(), 0);
  for (int k = 0; k < size(); ++k) pos_[tour_[k]] = k;
  is_awake_.assign(tour_.size(), false);
  for (int k = 0; k < n; ++k) wake(tour_[k]);
}

template <DistanceFunction D>
Outcome OrOpt<D>::step(std::uint64_t budget) {
  if (outcome_ == Outcome::complete) return outcome_;
  std::uint64_t done = 0;
  while (!awake_.empty()) {
    if (done == budget) return outcome_ = Outcome::interrupted;
    const int a = awake_.front();
    Move best;
    improve_exchange(a, best);
    if (options_.segment_moves) improve_segment(a, best);
    if (best.kind == MoveKind::none) {  // a is quiet until a neighbour changes
      awake_.pop_front();
      is_awake_[a] = false;
      continue;
    }
    apply(best);
    ++done;
  }
  length_ = tour_length(*d_, best(), kind_);  // drop rounding drift
  return outcome_ = Outcome::complete;
}

// Remove (a,b), add (a,c) for c near a, while d(a,c) < d(a,b); reading the
// tour so that b follows a:
//   2-opt, e after c:   a b .. c e     -> (a,c),(b,e): reverse b..c.
//   3-opt, chain:       then, in that new tour, remove (b,e),(f,g) with f
//                       near e, add (e,f),(g,b): a second 2-opt.
//   3-opt, split, e before c: a b .. e c .. a leaves the path b..e and the
//                       cycle c..a; remove (f,g) from the cycle with f near
//                       e, add (e,f),(g,b). Every gain along the way stays
//                       positive (Lin & Kernighan's rule), so f is searched
//                       only while d(e,f) < d(a,b) - d(a,c) + d(c,e).
template <DistanceFunction D>
void OrOpt<D>::improve_exchange(int a, Move& best) const {
  if (size() < 4) return;
  const bool deep = options_.three_opt_moves && size() >= 6;
  for (const bool forward : {true, false}) {
    const int b = next(a, forward);
    if (fixed(a, b)) continue;
    const double ab = dist(a, b);
    for (const int c : near_[a]) {
      const double ac = dist(a, c);
      if (ac >= ab) break;
      if (c == b) continue;
      for (const bool split : {false, true}) {
        if (split && !deep) break;
        const int e = next(c, split ? !forward : forward);
        if (e == a || e == b || fixed(c, e)) continue;
        const double gain = ab - ac + dist(c, e);  // with (c,e) removed
        if (!split) {
          const double delta = dist(b, e) - gain;
          if (delta < best.delta)
            best = {.kind = MoveKind::two_opt,
                    .delta = delta,
                    .exchange = {.a = a, .b = b, .c = c, .e = e}};
        }
        if (!deep || e == end_) continue;
        for (const int f : near_[e]) {
          const double ef = dist(e, f);
          if (ef >= gain) break;
          if (f == a || f == b || f == c) continue;
          if (!split) {  // in the tour after the 2-opt, g precedes f
            const bool reversed = forward ? between(b, f, c) : between(c, f, b);
            const int g = next(f, reversed ? forward : !forward);
            if (g == b || g == e || fixed(f, g)) continue;
            const double delta = ef + dist(g, b) - dist(f, g) - gain;
            if (delta < best.delta)
              best = {.kind = MoveKind::chain,
                      .delta = delta,
                      .exchange = {.a = a, .b = b, .c = c, .e = e, .f = f, .g = g}};
          } else {  // f on the cycle c..a, either neighbour g of it
            if (!(forward ? between(c, f, a) : between(a, f, c))) continue;
            for (const bool after : {true, false}) {
              const int g = next(f, after ? forward : !forward);
              if (g == b || g == e || g == c || fixed(f, g)) continue;
              const double delta = ef + dist(g, b) - dist(f, g) - gain;
              if (delta < best.delta)
                best = {.kind = after ? MoveKind::split_next : MoveKind::split_prev,
                        .delta = delta,
                        .exchange = {.a = a, .b = b, .c = c, .e = e, .f = f, .g = g}};
            }
          }
        }
      }
    }
  }
}

// Move the segment a..e (1..3 cities from a, either direction) from between
// p and x into an edge (u,v) next to a neighbour of a or of e.
template <DistanceFunction D>
void OrOpt<D>::improve_segment(int a, Move& best) const {
  for (int len = 1; len <= 3 && len + 3 <= size(); ++len) {
    for (const bool forward : {true, false}) {
      if (len == 1 && !forward) break;
      int seg[3] = {a, -1, -1};
      for (int k = 1; k < len; ++k) seg[k] = next(seg[k - 1], forward);
      const int e = seg[len - 1], p = next(a, !forward), x = next(e, forward);
      if (fixed(p, a) || fixed(e, x) || (len > 1 && (seg[1] == end_ || seg[len - 1] == end_)))
        continue;
      const double gain = dist(p, a) + dist(e, x) - dist(p, x);
      if (gain <= kMinImprovement) continue;
      const auto inside = [&](int c) { return c == seg[0] || c == seg[1] || c == seg[2]; };
      for (const int end : {a, e}) {  // the end that lands next to c
        if (end == e && len == 1) break;
        const int other = end == a ? e : a;
        for (const int c : near_[end]) {
          const double ec = dist(end, c);
          if (ec >= gain) break;
          if (inside(c)) continue;
          for (const int v : {succ(c), pred(c)}) {
            if (inside(v) || fixed(c, v)) continue;
            const double delta = ec + dist(other, v) - dist(c, v) - gain;
            if (delta < best.delta) {
              best = {.kind = MoveKind::segment,
                      .delta = delta,
                      .segment = {.first = a,
                                  .last = e,
                                  .forward = forward,
                                  .first_neighbour = end == a ? c : v,
                                  .last_neighbour = end == a ? v : c}};
            }
          }
        }
      }
    }
  }
}

template <DistanceFunction D>
void OrOpt<D>::apply(const Move& m) {
  if (m.kind != MoveKind::segment) {
    const int a = m.exchange.a, b = m.exchange.b, c = m.exchange.c, e = m.exchange.e;
    const int f = m.exchange.f, g = m.exchange.g;
    switch (m.kind) {
      case MoveKind::two_opt:
        exchange(a, b, c, e);
        break;
      case MoveKind::chain:  // a c .. b e .. g f  ->  a c .. b g .. e f
        exchange(a, b, c, e);
        exchange(b, e, g, f);
        break;
      case MoveKind::split_next:  // a b .. e c .. f g .. -> reverse c..f, then g..a
        exchange(e, c, f, g);
        exchange(c, g, a, b);
        break;
      case MoveKind::split_prev:  // a b .. e [c .. g] [f .. a] -> swap the two
        exchange(e, c, a, b);
        exchange(e, a, f, g);
        exchange(a, g, c, b);
        break;
      default:
        break;
    }
    for (const int x : {a, b, c, e}) wake(x);
    if (m.kind != MoveKind::two_opt) wake(f), wake(g);
  } else {
    // p a..e x ... u v (reading in the segment's direction), made into
    // p x ... u a..e v by three 2-opt moves (see the header comment).
    const Segment& sm = m.segment;
    const int a = sm.first, e = sm.last;
    const int p = next(a, !sm.forward), x = next(e, sm.forward);
    int u = sm.first_neighbour, v = sm.last_neighbour;  // wanted: a next to u
    const bool swapped = next(u, sm.forward) != v;
    if (swapped) std::swap(u, v);                  // now u comes first, reading that way
    exchange(p, a, u, v);                          // p u ... x e..a v
    exchange(p, u, x, e);                          // p x ... u e..a v
    if (!swapped && a != e) exchange(u, e, a, v);  // p x ... u a..e v
    for (const int y : {p, a, e, x, u, v}) wake(y);
  }
  length_ += m.delta;
  ++moves_;
}

template <DistanceFunction D>
void OrOpt<D>::exchange(int a, int b, int c, int e) {
  if (succ(a) != b) std::swap(a, b), std::swap(c, e);
  assert(succ(a) == b && succ(c) == e);
  reverse_path(b, c);
}

// Reverses the forward path from..to, or, if shorter, the rest of the cycle:
// the same cycle, read the other way round.
template <DistanceFunction D>
void OrOpt<D>::reverse_path(int from, int to) {
  const int n = size();
  int i = pos_[from], j = pos_[to];
  int len = (j - i + n) % n + 1;
  if (2 * len > n) {
    i = j + 1 == n ? 0 : j + 1;
    j = pos_[from] == 0 ? n - 1 : pos_[from] - 1;
    len = n - len;
  }
  for (int k = 0; k < len / 2; ++k) {
    std::swap(tour_[i], tour_[j]);
    pos_[tour_[i]] = i;
    pos_[tour_[j]] = j;
    i = i + 1 == n ? 0 : i + 1;
    j = j == 0 ? n - 1 : j - 1;
  }
}

template <DistanceFunction D>
void OrOpt<D>::wake(int c) {
  if (c == end_ || is_awake_[c]) return;
  is_awake_[c] = true;
  awake_.push_back(c);
}

template <DistanceFunction D>
Tour OrOpt<D>::best() const {
  const int n = d_->size();
  Tour t;
  t.reserve(static_cast<std::size_t>(n));
  // Walk from the first city; an open tour walks away from END.
  const bool forward = kind_ == TourKind::closed || pred(first_) == end_;
  for (int c = first_; static_cast<int>(t.size()) < n; c = next(c, forward)) t.push_back(c);
  return t;
}

extern template class OrOpt<DistanceMatrix>;
extern template class OrOpt<EuclideanPoints>;

static_assert(AnytimeAlgorithm<OrOpt<DistanceMatrix>>);
static_assert(AnytimeAlgorithm<OrOpt<EuclideanPoints>>);

}  // namespace courier
