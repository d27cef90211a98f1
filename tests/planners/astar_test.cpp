// The resumable anytime A* (planners/astar.hpp) on the grid environment
// (sim/grid_environment.hpp) and on a weighted graph, checked against
// independent references: our BFS (sim/bfs.hpp), Boost.Graph's
// breadth_first_search and dijkstra_shortest_paths, and the Moving AI
// benchmark problems' published octile lengths.
#include <doctest/doctest.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/grid_graph.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planners/astar.hpp"
#include "planners/detail/open_list.hpp"
#include "sim/bfs.hpp"
#include "sim/grid.hpp"
#include "sim/grid_environment.hpp"
#include "sim/map_file.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"
#include "tools/scenario/map_files.hpp"

namespace {

using namespace courier;

// Under the sanitizers (tools/test sets COURIER_SANITIZED=1) run 10x fewer
// random instances.
int reduced(int count) {
  const char* sanitized = std::getenv("COURIER_SANITIZED");
  const bool slow = sanitized != nullptr && std::string_view(sanitized) == "1";
  return slow ? std::max(1, count / 10) : count;
}

// A grid from rows of '.' (free) and '#' (blocked).
Grid ascii_grid(const std::vector<std::string>& rows) {
  Grid grid(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) grid.set_blocked({x, y}, rows[y][x] == '#');
  }
  return grid;
}

// A walk: free cells, each a 4-neighbour of the one before, from `start`.
bool is_walk_from(const Grid& grid, const std::vector<Cell>& path, Cell start) {
  if (path.empty() || path.front() != start) return false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (grid.blocked(path[i])) return false;
    if (i > 0 && manhattan(path[i - 1], path[i]) != 1) return false;
  }
  return true;
}

int moves(const std::vector<Cell>& path) { return static_cast<int>(path.size()) - 1; }

// The legs of a random standard world: start -> d1 -> d2 -> ...
std::vector<std::pair<Cell, Cell>> legs_of(const World& world) {
  std::vector<std::pair<Cell, Cell>> legs;
  Cell from = world.start;
  for (const Cell to : world.deliveries) {
    legs.emplace_back(from, to);
    from = to;
  }
  return legs;
}

World small_standard_world(int i, int deliveries) {
  const int width = 32 + (i * 7) % 33;  // 32 .. 64
  const int height = 32 + (i * 13) % 33;
  return random_world(width, height, kStandardDensity, deliveries, 1000 + i);
}

// Boost.Graph's BFS on a grid_graph with the blocked cells filtered out:
// an independent reference. Distances by Grid::index, -1 if unreached.
struct FreeVertex {
  const Grid* grid = nullptr;
  bool operator()(const boost::grid_graph<2>::vertex_descriptor& v) const {
    return grid->free({static_cast<int>(v[0]), static_cast<int>(v[1])});
  }
};

std::vector<int> boost_bfs_distances(const Grid& grid, Cell source) {
  using Graph = boost::grid_graph<2>;
  const Graph graph(Graph::vertex_descriptor{
      {static_cast<std::size_t>(grid.width()), static_cast<std::size_t>(grid.height())}});
  const boost::filtered_graph<Graph, boost::keep_all, FreeVertex> free_graph(
      graph, boost::keep_all(), FreeVertex{&grid});
  const auto index = get(boost::vertex_index, graph);
  std::vector<int> dist(grid.size(), -1);
  std::vector<boost::default_color_type> color(grid.size());
  const auto dist_map = boost::make_iterator_property_map(dist.begin(), index);
  const Graph::vertex_descriptor s{
      {static_cast<std::size_t>(source.x), static_cast<std::size_t>(source.y)}};
  put(dist_map, s, 0);
  boost::breadth_first_search(
      free_graph, s,
      boost::visitor(
          boost::make_bfs_visitor(boost::record_distances(dist_map, boost::on_tree_edge())))
          .color_map(boost::make_iterator_property_map(color.begin(), index)));
  std::vector<int> by_cell(grid.size(), -1);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Graph::vertex_descriptor v{{static_cast<std::size_t>(x), static_cast<std::size_t>(y)}};
      by_cell[grid.index({x, y})] = dist[get(index, v)];
    }
  }
  return by_cell;
}

// What a search shows from outside after a step: compared for resumption.
struct Snapshot {
  Outcome outcome;
  std::uint64_t work;
  std::uint64_t generated;
  std::size_t open;
  std::vector<Cell> path;
  friend bool operator==(const Snapshot&, const Snapshot&) = default;
};

Snapshot snapshot(const GridAStar& search) {
  return {search.outcome(), search.work_done(), search.generated(), search.open_size(),
          search.best_path()};
}

}  // namespace

TEST_CASE("A* follows the only corridor of a small map and stops at the goal") {
  // S = (0,0), G = (4,3); one shortest path, no side branches.
  const Grid grid = ascii_grid({"...##",  //
                                "##.##",  //
                                "##...",  //
                                "####."});
  const GridEnvironment env(grid);
  GridAStar search(env, {0, 0}, {4, 3});
  CHECK(search.best_path() == std::vector<Cell>{{0, 0}});
  CHECK(search.step(3) == Outcome::interrupted);
  CHECK(search.best_path() == std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {2, 1}});
  CHECK(search.step(100) == Outcome::complete);
  CHECK(search.work_done() == 8);  // the 8 cells of the corridor, goal included
  CHECK(search.best_path() ==
        std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {3, 2}, {4, 2}, {4, 3}});
  CHECK(search.step(100) == Outcome::complete);
  CHECK(search.work_done() == 8);
}

TEST_CASE("ties toward larger g expand only the path on an open grid, toward smaller g all of it") {
  // Every cell of an obstacle-free 10 x 10 grid has f = 18 from (0,0) to (9,9).
  const Grid grid(10, 10);
  const GridEnvironment env(grid);
  GridAStar deep(env, {0, 0}, {9, 9});
  CHECK(deep.step(1000) == Outcome::complete);
  CHECK(deep.work_done() == 19);
  GridAStar wide(env, {0, 0}, {9, 9}, {.ties = TieBreak::smaller_g});
  CHECK(wide.step(1000) == Outcome::complete);
  CHECK(wide.work_done() == 100);
  CHECK(moves(deep.best_path()) == 18);
  CHECK(moves(wide.best_path()) == 18);
}

TEST_CASE("an interrupted path ends at the least-f open state nearest the goal, either tie rule") {
  // After expanding (0,0) and (1,0) on an open grid, the open states are
  // (0,1) with g = 1 and (2,0), (1,1) with g = 2, all with f = 18. The
  // endpoint is the least h, then least id: (2,0), even when ties toward
  // smaller g put (0,1) at the head of the open list.
  const Grid grid(10, 10);
  const GridEnvironment env(grid);
  for (const TieBreak ties : {TieBreak::larger_g, TieBreak::smaller_g}) {
    GridAStar search(env, {0, 0}, {9, 9}, {.ties = ties});
    CHECK(search.step(2) == Outcome::interrupted);
    CHECK(search.best_path() == std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}});
  }
}

TEST_CASE("a search from the goal to itself completes with one expansion") {
  const Grid grid(4, 4);
  const GridEnvironment env(grid);
  GridAStar search(env, {2, 1}, {2, 1});
  CHECK(search.step(0) == Outcome::interrupted);
  CHECK(search.step(1) == Outcome::complete);
  CHECK(search.work_done() == 1);
  CHECK(search.best_path() == std::vector<Cell>{{2, 1}});
}

TEST_CASE("A* finds shortest paths, as long as BFS's, on thousands of random standard worlds") {
  const int worlds = reduced(3000);
  int legs_checked = 0;
  for (int i = 0; i < worlds; ++i) {
    const World world = small_standard_world(i, 2);
    const GridEnvironment env(world.grid);
    for (const auto& [from, to] : legs_of(world)) {
      for (const TieBreak ties : {TieBreak::larger_g, TieBreak::smaller_g}) {
        GridAStar search(env, from, to, {.ties = ties});
        REQUIRE(search.step(std::numeric_limits<std::uint64_t>::max()) == Outcome::complete);
        const std::vector<Cell> path = search.best_path();
        REQUIRE(is_walk_from(world.grid, path, from));
        REQUIRE(path.back() == to);
        REQUIRE(moves(path) == bfs_distance(world.grid, from, to));
        ++legs_checked;
      }
    }
  }
  CHECK(legs_checked == 2 * 2 * worlds);
}

TEST_CASE("A* path lengths equal Boost.Graph breadth-first distances on hundreds of worlds") {
  const int worlds = reduced(300);
  for (int i = 0; i < worlds; ++i) {
    const World world = small_standard_world(5000 + i, 4);
    const GridEnvironment env(world.grid);
    for (const auto& [from, to] : legs_of(world)) {
      const std::vector<int> reference = boost_bfs_distances(world.grid, from);
      GridAStar search(env, from, to);
      REQUIRE(search.step(std::numeric_limits<std::uint64_t>::max()) == Outcome::complete);
      const std::vector<Cell> path = search.best_path();
      REQUIRE(is_walk_from(world.grid, path, from));
      REQUIRE(path.back() == to);
      REQUIRE(moves(path) == reference[world.grid.index(to)]);
    }
  }
}

TEST_CASE("A* solves Moving AI problems on every map within the octile bounds") {
  // 4-connected optimum L4: BFS gives it; the data README bounds it by
  // max(octile, |dx| + |dy|) <= L4 <= sqrt(2) * octile (8-decimal lengths).
  namespace fs = std::filesystem;
  const fs::path root = fs::path(COURIER_DATA_DIR) / "movingai";
  std::map<std::string, std::vector<ScenProblem>> scens_by_map;  // map path -> problems
  std::vector<std::string> maps;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() == ".map") maps.push_back(entry.path().string());
    if (entry.path().extension() == ".scen") {
      std::vector<ScenProblem> problems = load_scen(entry.path().string());
      REQUIRE(!problems.empty());
      const std::string map = (entry.path().parent_path() / problems.front().map).string();
      auto& all = scens_by_map[map];
      all.insert(all.end(), problems.begin(), problems.end());
    }
  }
  std::sort(maps.begin(), maps.end());
  REQUIRE(maps.size() >= 30);
  const int per_map = reduced(10);
  for (const std::string& map : maps) {
    CAPTURE(map);
    const Grid grid = load_map(map);
    const GridEnvironment env(grid);
    const std::vector<ScenProblem>& problems = scens_by_map[map];
    REQUIRE(problems.size() >= static_cast<std::size_t>(per_map));
    for (int k = 0; k < per_map; ++k) {
      // Evenly spread over the file, which is sorted by bucket: the last is
      // among the longest problems.
      const ScenProblem& p = problems[(problems.size() - 1) * k / (per_map - 1 + (per_map == 1))];
      CAPTURE(p.start.x);
      CAPTURE(p.start.y);
      CAPTURE(p.goal.x);
      CAPTURE(p.goal.y);
      REQUIRE(p.width == grid.width());
      REQUIRE(p.height == grid.height());
      GridAStar search(env, p.start, p.goal);
      REQUIRE(search.step(std::numeric_limits<std::uint64_t>::max()) == Outcome::complete);
      const std::vector<Cell> path = search.best_path();
      REQUIRE(is_walk_from(grid, path, p.start));
      REQUIRE(path.back() == p.goal);
      const int l4 = moves(path);
      CHECK(l4 == bfs_distance(grid, p.start, p.goal));
      CHECK(l4 >= std::max(p.optimal_length - 1e-4, double(manhattan(p.start, p.goal))));
      CHECK(l4 <= std::sqrt(2.0) * p.optimal_length + 1e-4);
    }
  }
}

TEST_CASE("an interrupted A* returns a walk from the start to an open state of optimal g") {
  // At every interruption point the path is a walk from the start; before the
  // goal is generated it ends at the least-f open state, whose g is optimal
  // (BFS distance) and whose f never decreases and never exceeds the optimum.
  const int worlds = reduced(150);
  for (int i = 0; i < worlds; ++i) {
    const World world = random_world(64, 64, kStandardDensity, 1, 9000 + i);
    const Cell from = world.start;
    const Cell to = world.deliveries[0];
    const std::vector<int> dist = bfs_distances(world.grid, from);
    const int optimum = dist[world.grid.index(to)];
    const GridEnvironment env(world.grid);
    for (const TieBreak ties : {TieBreak::larger_g, TieBreak::smaller_g}) {
      GridAStar search(env, from, to, {.ties = ties});
      int last_f = 0;
      bool ok = true;
      while (search.step(1) == Outcome::interrupted) {
        const std::vector<Cell> path = search.best_path();
        ok = ok && is_walk_from(world.grid, path, from);
        const Cell end = path.back();
        if (end == to) {
          ok = ok && moves(path) >= optimum;
        } else {
          const int f = moves(path) + manhattan(end, to);
          ok = ok && moves(path) == dist[world.grid.index(end)] && f >= last_f && f <= optimum;
          last_f = f;
        }
        if (!ok) break;
      }
      CAPTURE(i);
      CHECK(ok);
      CHECK(search.outcome() == Outcome::complete);
      CHECK(moves(search.best_path()) == optimum);
    }
  }
}

TEST_CASE("resuming an interrupted A* gives exactly what one uninterrupted run gives") {
  const int worlds = reduced(300);
  Rng rng(77);
  for (int i = 0; i < worlds; ++i) {
    const World world = random_world(64, 64, kStandardDensity, 1, 20000 + i);
    const GridEnvironment env(world.grid);
    const TieBreak ties = i % 2 == 0 ? TieBreak::larger_g : TieBreak::smaller_g;
    GridAStar sliced(env, world.start, world.deliveries[0], {.ties = ties});
    std::uint64_t total = 0;
    while (sliced.outcome() == Outcome::interrupted) {
      // Budgets from 0 to a few hundred, small ones more often.
      const std::uint64_t budget = rng.below(4) == 0 ? rng.below(400) : rng.below(8);
      sliced.step(budget);
      total += budget;
      GridAStar whole(env, world.start, world.deliveries[0], {.ties = ties});
      whole.step(total);
      CAPTURE(i);
      CAPTURE(total);
      REQUIRE(snapshot(sliced) == snapshot(whole));
    }
    CHECK(sliced.outcome() == Outcome::complete);
  }
}

TEST_CASE("A* is deterministic: equal problems give equal paths and counters") {
  for (int i = 0; i < reduced(50); ++i) {
    const World a = random_world(64, 64, kStandardDensity, 3, 400 + i);
    const World b = random_world(64, 64, kStandardDensity, 3, 400 + i);
    const GridEnvironment env_a(a.grid);
    const GridEnvironment env_b(b.grid);
    for (std::size_t k = 0; k < a.deliveries.size(); ++k) {
      GridAStar x(env_a, a.start, a.deliveries[k]);
      GridAStar y(env_b, b.start, b.deliveries[k]);
      x.step(37);
      y.step(37);
      CHECK(snapshot(x) == snapshot(y));
      x.step(1'000'000);
      y.step(1'000'000);
      CHECK(snapshot(x) == snapshot(y));
    }
  }
}

TEST_CASE("an unreachable goal exhausts the open list after expanding the start's component") {
  SUBCASE("a walled-in goal") {
    const Grid grid = ascii_grid({".....",  //
                                  ".###.",  //
                                  ".#.#.",  //
                                  ".###.",  //
                                  "....."});
    const GridEnvironment env(grid);
    GridAStar search(env, {0, 0}, {2, 2});
    CHECK(search.step(15) == Outcome::interrupted);
    CHECK(!search.best_path().empty());
    CHECK(search.step(100) == Outcome::exhausted);
    CHECK(search.work_done() == 16);  // the ring of free cells, each once
    CHECK(search.best_path().empty());
    CHECK(search.step(100) == Outcome::exhausted);
  }
  SUBCASE("goals in other components of dense random grids") {
    int unreachable = 0;
    for (int i = 0; i < reduced(200); ++i) {
      const Grid grid = random_grid(40, 40, 0.45, 600 + i);
      const std::vector<int> label = component_labels(grid);
      std::vector<int> size(grid.size(), 0);
      for (const int l : label) {
        if (l >= 0) ++size[static_cast<std::size_t>(l)];
      }
      Cell from{-1, -1};
      Cell to{-1, -1};
      for (std::size_t c = 0; c < grid.size(); ++c) {
        if (label[c] < 0) continue;
        if (from.x < 0) {
          from = grid.cell(c);
        } else if (label[c] != label[grid.index(from)]) {
          to = grid.cell(c);
          break;
        }
      }
      if (to.x < 0) continue;
      const GridEnvironment env(grid);
      GridAStar search(env, from, to);
      CHECK(search.step(1'000'000) == Outcome::exhausted);
      CHECK(search.work_done() == size[static_cast<std::size_t>(label[grid.index(from)])]);
      ++unreachable;
    }
    CHECK(unreachable > reduced(200) / 2);
  }
}

TEST_CASE("a blocked or out-of-range start or goal makes the search invalid") {
  const Grid grid = ascii_grid({"..#",  //
                                "...",  //
                                "#.."});
  const GridEnvironment env(grid);
  const std::vector<std::pair<Cell, Cell>> bad{
      {{2, 0}, {1, 1}}, {{1, 1}, {0, 2}}, {{-1, 0}, {1, 1}}, {{1, 1}, {3, 0}}, {{0, 5}, {9, 9}}};
  for (const auto& [from, to] : bad) {
    GridAStar search(env, from, to);
    CHECK(search.outcome() == Outcome::invalid);
    CHECK(search.step(10) == Outcome::invalid);
    CHECK(search.work_done() == 0);
    CHECK(search.best_path().empty());
  }
}

TEST_CASE("a suspended search's memory depends on the cells it touched, not on the world's size") {
  const Grid small(256, 256);
  const Grid large(4096, 4096);
  const GridEnvironment small_env(small);
  const GridEnvironment large_env(large);
  GridAStar in_small(small_env, {100, 100}, {180, 160});
  GridAStar in_large(large_env, {100, 100}, {180, 160});
  in_small.step(100);
  in_large.step(100);
  CHECK(snapshot(in_small) == snapshot(in_large));
  CHECK(in_small.memory_bytes() == in_large.memory_bytes());
  CHECK(in_large.memory_bytes() < 64 * 1024);
}

namespace {

// A directed graph with integer edge costs, as an A* environment with a zero
// heuristic (A* is then Dijkstra's algorithm).
struct WeightedGraph {
  using State = int;
  using Cost = int;
  std::vector<std::vector<std::pair<int, int>>> out;  // (target, cost) per node

  bool valid(int s) const { return s >= 0 && s < static_cast<int>(out.size()); }
  std::size_t id_count() const { return out.size(); }
  std::size_t id(int s) const { return static_cast<std::size_t>(s); }
  int state(std::size_t i) const { return static_cast<int>(i); }
  int heuristic(int, int) const { return 0; }
  template <class Visit>
  void for_each_successor(int s, Visit&& visit) const {
    for (const auto& [t, c] : out[static_cast<std::size_t>(s)]) visit(t, c);
  }
};
static_assert(AStarEnvironment<WeightedGraph>);

}  // namespace

TEST_CASE("A* over a weighted graph environment matches Boost.Graph Dijkstra distances") {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                            boost::property<boost::edge_weight_t, int>>;
  Rng rng(5);
  int unreachable = 0;
  for (int trial = 0; trial < reduced(300); ++trial) {
    const int n = rng.between(2, 60);
    const int m = rng.between(0, 3 * n);
    WeightedGraph env{std::vector<std::vector<std::pair<int, int>>>(static_cast<std::size_t>(n))};
    Graph graph(static_cast<std::size_t>(n));
    for (int e = 0; e < m; ++e) {
      const int s = rng.between(0, n - 1);
      const int t = rng.between(0, n - 1);
      const int c = rng.between(1, 20);
      env.out[static_cast<std::size_t>(s)].emplace_back(t, c);
      boost::add_edge(static_cast<std::size_t>(s), static_cast<std::size_t>(t), c, graph);
    }
    const int from = rng.between(0, n - 1);
    const int to = rng.between(0, n - 1);
    std::vector<int> dist(static_cast<std::size_t>(n));
    boost::dijkstra_shortest_paths(graph, static_cast<std::size_t>(from),
                                   boost::distance_map(dist.data()));
    AStar<WeightedGraph> search(env, from, to);
    const Outcome outcome = search.step(1'000'000);
    CAPTURE(trial);
    if (dist[static_cast<std::size_t>(to)] == std::numeric_limits<int>::max()) {
      CHECK(outcome == Outcome::exhausted);
      ++unreachable;
      continue;
    }
    REQUIRE(outcome == Outcome::complete);
    const std::vector<int> path = search.best_path();
    REQUIRE(path.front() == from);
    REQUIRE(path.back() == to);
    int cost = 0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      int cheapest = std::numeric_limits<int>::max();
      for (const auto& [t, c] : env.out[static_cast<std::size_t>(path[k - 1])]) {
        if (t == path[k]) cheapest = std::min(cheapest, c);
      }
      REQUIRE(cheapest != std::numeric_limits<int>::max());  // consecutive states are an edge
      cost += cheapest;
    }
    CHECK(cost == dist[static_cast<std::size_t>(to)]);
  }
  CHECK(unreachable > 0);
}

TEST_CASE("the open list with its front slot pops in the order of a plain heap") {
  // Random interleavings of pushes and pops of distinct keys, against
  // std::priority_queue; small key ranges make the front slot busy.
  Rng rng(11);
  for (int trial = 0; trial < reduced(200); ++trial) {
    detail::OpenList<std::uint64_t, std::greater<>> open;
    std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> reference;
    std::uint64_t serial = 0;  // low bits make every key distinct
    const std::uint64_t range = 1 + rng.below(50);
    bool same = true;
    for (int op = 0; op < 500 && same; ++op) {
      if (reference.empty() || rng.below(3) != 0) {
        const std::uint64_t key = rng.below(range) << 20 | serial++;
        open.push(key);
        reference.push(key);
      } else {
        same = open.top() == reference.top();
        open.pop();
        reference.pop();
      }
      same = same && open.size() == reference.size();
    }
    while (same && !reference.empty()) {
      same = open.top() == reference.top();
      open.pop();
      reference.pop();
    }
    CAPTURE(trial);
    CHECK(same);
    CHECK(open.empty());
  }
}
