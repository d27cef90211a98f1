// The length of a minimum spanning tree over n cities (Prim's algorithm on
// the dense distance function, O(n^2)).
//
// Why here: it is a cheap statistic of where the cities are, and it brackets
// the tour the planners look for (an open tour is a spanning path, so it is
// never shorter than the tree, and walking the tree twice is a tour, so the
// optimum is at most twice it). The tour model conditions its prediction of
// 2-opt's result on it (tools/scenario/profile_yaml.hpp).
#pragma once

#include <limits>
#include <vector>

#include "planners/tour.hpp"

namespace courier {

template <DistanceFunction D>
double spanning_tree_length(const D& d) {
  const int n = d.size();
  if (n <= 1) return 0;
  std::vector<double> link(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<char> in_tree(static_cast<std::size_t>(n), 0);
  link[0] = 0;
  double length = 0;
  for (int added = 0; added < n; ++added) {
    int next = -1;
    for (int i = 0; i < n; ++i)
      if (!in_tree[i] && (next < 0 || link[i] < link[next])) next = i;
    in_tree[next] = 1;
    length += link[next];
    for (int i = 0; i < n; ++i)
      if (!in_tree[i] && d(next, i) < link[i]) link[i] = d(next, i);
  }
  return length;
}

}  // namespace courier
