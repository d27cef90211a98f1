// Exact shortest tours by dynamic programming over subsets (Held & Karp
// 1962; Bellman 1962): the reference optimum for small instances.
//
// cost[S][j] = shortest path from `start` through exactly the cities of S,
// ending at j in S; cost[S][j] = min over i in S-{j} of cost[S-{j}][i] + d(i,j).
// An OPEN tour (start fixed, end free) is the best cost[all][j]; a CLOSED
// tour adds d(j, start). O(2^n n^2) time and O(2^n n) memory: n = 16 takes
// milliseconds; n is limited to kHeldKarpMaxCities (about 90 MB at 20).
// Guarantee: optimal; ties go to the smaller predecessor id, so the tour
// returned is deterministic.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "planners/tour.hpp"

namespace courier {

inline constexpr int kHeldKarpMaxCities = 20;

struct ExactTour {
  Tour tour;  // tour[0] == start
  double length = 0;
};

template <DistanceFunction D>
ExactTour held_karp(const D& d, TourKind kind, int start = 0) {
  const int n = d.size();
  assert(1 <= n && n <= kHeldKarpMaxCities && 0 <= start && start < n);
  // Cities other than `start` are renumbered 0..m-1; bit k of S is city[k].
  std::vector<int> city;
  for (int c = 0; c < n; ++c)
    if (c != start) city.push_back(c);
  const int m = n - 1;
  const std::size_t subsets = std::size_t{1} << m;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(subsets * static_cast<std::size_t>(std::max(m, 1)), inf);
  std::vector<std::int8_t> parent(cost.size(), -1);  // -1: came from start
  const auto at = [m](std::size_t s, int j) { return s * static_cast<std::size_t>(m) + j; };
  for (int j = 0; j < m; ++j) cost[at(std::size_t{1} << j, j)] = d(start, city[j]);
  for (std::size_t s = 1; s < subsets; ++s) {
    for (int j = 0; j < m; ++j) {
      if (!(s >> j & 1) || s == (std::size_t{1} << j)) continue;
      const std::size_t rest = s & ~(std::size_t{1} << j);
      double best = inf;
      int from = -1;
      for (int i = 0; i < m; ++i) {
        if (!(rest >> i & 1)) continue;
        const double c = cost[at(rest, i)] + d(city[i], city[j]);
        if (c < best) best = c, from = i;
      }
      cost[at(s, j)] = best;
      parent[at(s, j)] = static_cast<std::int8_t>(from);
    }
  }
  ExactTour out;
  if (m == 0) return {{start}, 0.0};
  const std::size_t all = subsets - 1;
  int last = -1;
  out.length = inf;
  for (int j = 0; j < m; ++j) {
    const double c = cost[at(all, j)] + (kind == TourKind::closed ? d(city[j], start) : 0.0);
    if (c < out.length) out.length = c, last = j;
  }
  out.tour.assign(static_cast<std::size_t>(n), start);
  std::size_t s = all;
  for (int k = n - 1; k >= 1; --k) {
    out.tour[static_cast<std::size_t>(k)] = city[last];
    const int from = parent[at(s, last)];
    s &= ~(std::size_t{1} << last);
    last = from;
  }
  return out;
}

extern template ExactTour held_karp(const DistanceMatrix&, TourKind, int);
extern template ExactTour held_karp(const EuclideanPoints&, TourKind, int);

}  // namespace courier
