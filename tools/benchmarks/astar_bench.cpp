// Expansions per second of our A* (planners/astar.hpp on
// sim/grid_environment.hpp) beside Boost.Graph's astar_search on the same
// standard worlds (p = 0.2) and the same far-apart reachable pairs, in one
// run, so that the ratio is measured under the same machine load.
//
// Boost's astar_search stops only by a visitor throwing at the goal, and
// initialises its property maps over all W x H vertices at every call; the
// maps themselves are allocated once, outside the timed loop. The sliced
// variants step our search in slices of 64 or 1000 expansions, to show what
// pausing and resuming costs.
//
// The `expansions` counter (kIsRate, per CPU second) is the figure to
// compare; `search_bytes` is what one of our searches holds when it ends.
#include <benchmark/benchmark.h>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/grid_graph.hpp>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "planners/astar.hpp"
#include "sim/grid.hpp"
#include "sim/grid_environment.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"

namespace {

using namespace courier;

struct Instance {
  Grid grid;
  std::vector<std::pair<Cell, Cell>> pairs;
};

// A standard world of side x side cells and its pairs (8 at 1024, 4 at
// 4096): start in the top-left eighth, goal in the bottom-right eighth (d
// about 1.75 side), both in the largest 4-connected component so each pair
// is reachable. Every benchmark iteration solves all pairs.
const Instance& instance(int side) {
  static std::map<int, Instance> cache;
  auto found = cache.find(side);
  if (found != cache.end()) return found->second;
  Instance made{random_grid(side, side, kStandardDensity, 2024), {}};
  const std::vector<int> label = component_labels(made.grid);
  std::vector<int> size;
  for (const int l : label) {
    if (l < 0) continue;
    if (static_cast<std::size_t>(l) >= size.size()) size.resize(static_cast<std::size_t>(l) + 1);
    ++size[static_cast<std::size_t>(l)];
  }
  int largest = 0;
  for (std::size_t l = 0; l < size.size(); ++l) {
    if (size[l] > size[static_cast<std::size_t>(largest)]) largest = static_cast<int>(l);
  }
  Rng rng(7);
  const int corner = side / 8;
  auto draw = [&](int lo) {
    Cell c;
    do {
      c = {rng.between(lo, lo + corner - 1), rng.between(lo, lo + corner - 1)};
    } while (label[made.grid.index(c)] != largest);
    return c;
  };
  for (int k = 0; k < (side >= 4096 ? 4 : 8); ++k) {
    const Cell from = draw(0);
    made.pairs.emplace_back(from, draw(side - corner));
  }
  return cache.emplace(side, std::move(made)).first->second;
}

void run_ours(benchmark::State& state, TieBreak ties, std::uint64_t slice) {
  const Instance& in = instance(static_cast<int>(state.range(0)));
  const GridEnvironment env(in.grid);
  std::uint64_t expansions = 0;
  double bytes = 0;
  double searches = 0;
  for (auto _ : state) {
    for (const auto& [from, to] : in.pairs) {
      GridAStar search(env, from, to, {.ties = ties});
      while (search.step(slice) == Outcome::interrupted) {
      }
      expansions += search.work_done();
      bytes += static_cast<double>(search.memory_bytes());
      searches += 1;
      benchmark::DoNotOptimize(search.best_path());
    }
  }
  state.counters["expansions"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  // What one finished search of these (very long) pairs holds, on average.
  state.counters["search_bytes"] = benchmark::Counter(bytes / searches);
}

void BM_ours(benchmark::State& state) { run_ours(state, TieBreak::larger_g, UINT64_MAX); }
void BM_ours_smaller_g(benchmark::State& state) {
  run_ours(state, TieBreak::smaller_g, UINT64_MAX);
}
void BM_ours_sliced_64(benchmark::State& state) { run_ours(state, TieBreak::larger_g, 64); }
void BM_ours_sliced_1000(benchmark::State& state) { run_ours(state, TieBreak::larger_g, 1000); }

// Boost.Graph: a grid_graph with the blocked cells filtered out.
using BoostGrid = boost::grid_graph<2>;
using Vertex = BoostGrid::vertex_descriptor;

struct FreeVertex {
  const Grid* grid = nullptr;
  bool operator()(const Vertex& v) const {
    return grid->free({static_cast<int>(v[0]), static_cast<int>(v[1])});
  }
};
using FreeGrid = boost::filtered_graph<BoostGrid, boost::keep_all, FreeVertex>;

struct Manhattan : boost::astar_heuristic<FreeGrid, int> {
  Vertex goal;
  explicit Manhattan(Vertex g) : goal(g) {}
  int operator()(const Vertex& v) const {
    const auto gap = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
    return static_cast<int>(gap(v[0], goal[0]) + gap(v[1], goal[1]));
  }
};

struct FoundGoal {};
struct StopAtGoal : boost::default_astar_visitor {
  Vertex goal;
  std::uint64_t* expansions;
  StopAtGoal(Vertex g, std::uint64_t* e) : goal(g), expansions(e) {}
  void examine_vertex(const Vertex& v, const FreeGrid&) const {
    ++*expansions;
    if (v == goal) throw FoundGoal{};
  }
};

void BM_boost_astar_search(benchmark::State& state) {
  const Instance& in = instance(static_cast<int>(state.range(0)));
  const auto side = static_cast<std::size_t>(state.range(0));
  const BoostGrid graph(Vertex{{side, side}});
  const FreeGrid free_grid(graph, boost::keep_all(), FreeVertex{&in.grid});
  const auto index = get(boost::vertex_index, graph);
  const std::size_t n = in.grid.size();
  std::vector<Vertex> predecessor(n);
  std::vector<int> distance(n);
  std::vector<int> rank(n);
  std::vector<boost::default_color_type> color(n);
  auto vertex = [](Cell c) {
    return Vertex{{static_cast<std::size_t>(c.x), static_cast<std::size_t>(c.y)}};
  };
  std::uint64_t expansions = 0;
  for (auto _ : state) {
    for (const auto& [from, to] : in.pairs) {
      try {
        boost::astar_search(
            free_grid, vertex(from), Manhattan(vertex(to)),
            boost::visitor(StopAtGoal(vertex(to), &expansions))
                .predecessor_map(boost::make_iterator_property_map(predecessor.begin(), index))
                .distance_map(boost::make_iterator_property_map(distance.begin(), index))
                .rank_map(boost::make_iterator_property_map(rank.begin(), index))
                .color_map(boost::make_iterator_property_map(color.begin(), index))
                .weight_map(boost::make_static_property_map<FreeGrid::edge_descriptor>(1)));
      } catch (const FoundGoal&) {
      }
      benchmark::DoNotOptimize(distance[in.grid.index(to)]);
    }
  }
  state.counters["expansions"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_boost_astar_search)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ours)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ours_sliced_64)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ours_sliced_1000)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ours_smaller_g)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
