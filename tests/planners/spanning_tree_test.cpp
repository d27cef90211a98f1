// spanning_tree_length against an independent reference (Boost.Graph's
// Kruskal), and the bounds that make it a statistic of the tour: the optimal
// open tour is a spanning path (never shorter than the tree) and at most
// twice the tree.
#include "planners/spanning_tree.hpp"

#include <doctest/doctest.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <cstdlib>
#include <random>
#include <vector>

#include "planners/held_karp.hpp"

namespace {

using namespace courier;

DistanceMatrix random_manhattan(int n, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> coord(0, 63);
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < n; ++i) p.emplace_back(coord(rng), coord(rng));
  return DistanceMatrix::from(n, [&](int i, int j) {
    return std::abs(p[i].first - p[j].first) + std::abs(p[i].second - p[j].second);
  });
}

double kruskal_length(const DistanceMatrix& d) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  using Edge = boost::graph_traits<Graph>::edge_descriptor;
  Graph g(static_cast<std::size_t>(d.size()));
  for (int i = 0; i < d.size(); ++i)
    for (int j = i + 1; j < d.size(); ++j) boost::add_edge(i, j, d(i, j), g);
  std::vector<Edge> tree;
  boost::kruskal_minimum_spanning_tree(g, std::back_inserter(tree));
  double length = 0;
  for (const Edge& e : tree) length += boost::get(boost::edge_weight, g, e);
  return length;
}

}  // namespace

TEST_CASE("the spanning tree's length equals Kruskal's on random instances") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const DistanceMatrix d = random_manhattan(2 + trial % 40, rng);
    CHECK(spanning_tree_length(d) == kruskal_length(d));  // integer lengths: exact
  }
  CHECK(spanning_tree_length(DistanceMatrix(1)) == 0);
  CHECK(spanning_tree_length(DistanceMatrix(0)) == 0);
}

TEST_CASE("the optimal open tour lies between the tree and twice the tree") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const DistanceMatrix d = random_manhattan(3 + trial % 10, rng);
    const double tree = spanning_tree_length(d);
    const double optimum = held_karp(d, TourKind::open).length;
    CHECK(optimum >= tree);
    CHECK(optimum <= 2 * tree);
  }
}
