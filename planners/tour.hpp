// Tours over a distance function: the shared vocabulary of two_opt.hpp,
// or_opt.hpp and held_karp.hpp.
//
// A tour is a sequence of city ids 0..n-1, each exactly once. It is either
// OPEN (the robot courier's case: start at tour[0], visit everything, stay at
// tour.back(); the start is fixed, the end is free) or CLOSED (the TSP's case:
// also return from tour.back() to tour[0]).
//
// The planners are generic over a distance function `D`: anything with
// `int size() const` and `double operator()(int i, int j) const`, symmetric,
// d(i, i) == 0. Two models are supplied: DistanceMatrix (dense, any metric,
// O(n^2) memory) and EuclideanPoints (computed on the fly, for large n).
// Integer distances (TSPLIB, Manhattan) are exact in a double up to 2^53, so
// tour lengths over them are exact too.
//
// Trap: the planners keep a reference to the distance function; it must
// outlive them.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <random>
#include <span>
#include <utility>
#include <vector>

namespace courier {

using Tour = std::vector<int>;

enum class TourKind { open, closed };

// Local search applies a move only if it shortens the tour by more than this,
// so that rounding in unrounded Euclidean distances cannot make it cycle.
// Integer distances improve by at least 1, so for them "improving" is exact.
inline constexpr double kMinImprovement = 1e-9;

template <class D>
concept DistanceFunction = requires(const D& d, int i, int j) {
  { d.size() } -> std::convertible_to<int>;
  { d(i, j) } -> std::convertible_to<double>;
};

// Dense n x n distances, row-major. Build it from any function with from().
class DistanceMatrix {
 public:
  DistanceMatrix() = default;
  explicit DistanceMatrix(int n)
      : n_(n), d_(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0) {}

  template <class F>
  static DistanceMatrix from(int n, F&& f) {
    DistanceMatrix m(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m.set(i, j, i == j ? 0.0 : static_cast<double>(f(i, j)));
    return m;
  }

  int size() const { return n_; }
  double operator()(int i, int j) const { return d_[index(i, j)]; }
  void set(int i, int j, double v) { d_[index(i, j)] = v; }

 private:
  std::size_t index(int i, int j) const {
    assert(0 <= i && i < n_ && 0 <= j && j < n_);
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j);
  }
  int n_ = 0;
  std::vector<double> d_;
};

struct Point {
  double x = 0;
  double y = 0;
};

// Unrounded Euclidean distance between points, computed on each call: O(n)
// memory, for the 10,000-city benchmarks where a matrix would be 800 MB.
class EuclideanPoints {
 public:
  explicit EuclideanPoints(std::vector<Point> points) : p_(std::move(points)) {}
  int size() const { return static_cast<int>(p_.size()); }
  double operator()(int i, int j) const {
    const Point& a = p_[static_cast<std::size_t>(i)];
    const Point& b = p_[static_cast<std::size_t>(j)];
    const double dx = a.x - b.x, dy = a.y - b.y;
    return std::sqrt(dx * dx + dy * dy);
  }
  const std::vector<Point>& points() const { return p_; }

 private:
  std::vector<Point> p_;
};

// Sum of the tour's legs; a closed tour adds the leg back to tour[0].
template <DistanceFunction D>
double tour_length(const D& d, const Tour& tour, TourKind kind) {
  double sum = 0;
  for (std::size_t k = 1; k < tour.size(); ++k) sum += d(tour[k - 1], tour[k]);
  if (kind == TourKind::closed && tour.size() > 1) sum += d(tour.back(), tour.front());
  return sum;
}

// True when `tour` holds each of 0..n-1 exactly once.
inline bool is_tour(const Tour& tour, int n) {
  if (static_cast<int>(tour.size()) != n) return false;
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  for (int c : tour) {
    if (c < 0 || c >= n || seen[static_cast<std::size_t>(c)]) return false;
    seen[static_cast<std::size_t>(c)] = true;
  }
  return true;
}

// Nearest-neighbour construction from `start`: always go to the closest
// unvisited city (ties toward the smaller id). O(n^2); typically 25% above
// optimal on random uniform points (Johnson & McGeoch 1997).
template <DistanceFunction D>
Tour nearest_neighbour_tour(const D& d, int start = 0) {
  const int n = d.size();
  assert(0 <= start && start < n);
  Tour tour{start};
  tour.reserve(static_cast<std::size_t>(n));
  std::vector<int> rest;  // unvisited cities, swap-removed
  for (int c = 0; c < n; ++c)
    if (c != start) rest.push_back(c);
  while (!rest.empty()) {
    const int here = tour.back();
    std::size_t best = 0;
    for (std::size_t k = 1; k < rest.size(); ++k) {
      const double dk = d(here, rest[k]), db = d(here, rest[best]);
      if (dk < db || (dk == db && rest[k] < rest[best])) best = k;
    }
    tour.push_back(rest[best]);
    rest[best] = rest.back();
    rest.pop_back();
  }
  return tour;
}

// The k nearest other cities of every city, nearest first (ties toward the
// smaller id). Built by brute force, O(n^2) distance calls, because the
// distance function is all we know of the cities.
class NeighbourLists {
 public:
  template <DistanceFunction D>
  NeighbourLists(const D& d, int k);

  std::span<const int> operator[](int city) const {
    return {near_.data() + static_cast<std::size_t>(city) * static_cast<std::size_t>(k_),
            static_cast<std::size_t>(k_)};
  }
  int k() const { return k_; }

 private:
  int k_;
  std::vector<int> near_;  // row-major n x k
};

template <DistanceFunction D>
NeighbourLists::NeighbourLists(const D& d, int k) : k_(std::min(k, std::max(d.size() - 1, 0))) {
  const int n = d.size();
  if (k_ == 0) return;
  near_.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(k_));
  std::vector<std::pair<double, int>> best;  // sorted, at most k_ entries
  for (int i = 0; i < n; ++i) {
    best.clear();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const std::pair<double, int> c{d(i, j), j};
      if (static_cast<int>(best.size()) == k_) {
        if (!(c < best.back())) continue;
        best.pop_back();
      }
      best.insert(std::upper_bound(best.begin(), best.end(), c), c);
    }
    for (const auto& [dist, j] : best) near_.push_back(j);
  }
}

// The greedy (multi-fragment) construction over the candidate edges of
// `near`: take candidate edges shortest first whenever both ends have degree
// < 2 and no cycle closes; then join the fragments, each end to the nearest
// free end (Bentley 1992; about 16-19% above optimal on random uniform
// points, against 25% for nearest neighbour, and a much better start for
// local search: Johnson & McGeoch 1997). The tour starts at `start`.
template <DistanceFunction D>
Tour greedy_tour(const D& d, const NeighbourLists& near, int start = 0) {
  const int n = d.size();
  assert(0 <= start && start < n);
  if (n < 3) return nearest_neighbour_tour(d, start);
  struct Edge {
    double length;
    int i, j;
  };
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i)
    for (const int j : near[i])
      if (i < j || std::find(near[j].begin(), near[j].end(), i) == near[j].end())
        edges.push_back({d(i, j), std::min(i, j), std::max(i, j)});
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.length != b.length ? a.length < b.length : std::pair(a.i, a.j) < std::pair(b.i, b.j);
  });
  std::vector<int> fragment(static_cast<std::size_t>(n));  // union-find
  std::iota(fragment.begin(), fragment.end(), 0);
  const auto root = [&](int c) {
    while (fragment[c] != c) c = fragment[c] = fragment[fragment[c]];
    return c;
  };
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  const auto link = [&](int i, int j) {
    adj[i].push_back(j);
    adj[j].push_back(i);
    fragment[root(i)] = root(j);
  };
  for (const Edge& e : edges)
    if (adj[e.i].size() < 2 && adj[e.j].size() < 2 && root(e.i) != root(e.j)) link(e.i, e.j);
  // Join the paths: from the far end of the growing path, go to the nearest
  // free end of another path (an isolated city is both ends of its path).
  const auto next_on_path = [&](int c, int prev) {
    for (const int x : adj[c])
      if (x != prev) return x;
    return -1;
  };
  const auto other_end = [&](int c) {
    for (int prev = -1, next; (next = next_on_path(c, prev)) >= 0; prev = c, c = next) {
    }
    return c;
  };
  std::vector<int> ends;
  for (int c = 0; c < n; ++c)
    if (adj[c].size() < 2) ends.push_back(c);
  const int first = ends.front();
  for (int tail = other_end(first);;) {
    int best = -1;
    for (const int c : ends)
      if (adj[c].size() < 2 && root(c) != root(tail) && (best < 0 || d(tail, c) < d(tail, best)))
        best = c;
    if (best < 0) break;
    const int new_tail = other_end(best);
    link(tail, best);
    tail = new_tail;
  }
  Tour order;
  order.reserve(static_cast<std::size_t>(n));
  for (int prev = -1, c = first; c >= 0;) {
    order.push_back(c);
    const int next = next_on_path(c, prev);
    prev = c;
    c = next;
  }
  assert(static_cast<int>(order.size()) == n);
  std::rotate(order.begin(), std::find(order.begin(), order.end(), start), order.end());
  return order;
}

namespace detail {
// An unbiased integer in [0, bound) by rejection: portable, unlike
// std::uniform_int_distribution, whose algorithm differs between libraries.
inline std::uint64_t bounded(std::mt19937_64& rng, std::uint64_t bound) {
  assert(bound > 0);
  const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % bound;
  }
}
}  // namespace detail

// A uniformly random order of 0..n-1 with `start` first (Fisher-Yates over
// the rest). The same seed gives the same tour on every platform.
inline Tour random_tour(int n, std::mt19937_64& rng, int start = 0) {
  assert(0 <= start && start < n);
  Tour tour{start};
  for (int c = 0; c < n; ++c)
    if (c != start) tour.push_back(c);
  for (std::size_t k = tour.size() - 1; k > 1; --k) {
    const auto j = 1 + detail::bounded(rng, k);  // in [1, k]
    std::swap(tour[k], tour[j]);
  }
  return tour;
}

}  // namespace courier
