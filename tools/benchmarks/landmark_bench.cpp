// What a world's landmark table costs to build (sim/landmarks.hpp) and what
// it saves alt's searches (sim/alt_planner.hpp), for k = 16, 32 and 64
// landmarks on the Moving AI maze maze512-32-9 (tests/data), in one run.
//
// BM_landmark_table builds the table from scratch each iteration
// (`table_bytes` is its memory). BM_alt_search runs 32 fixed random pairs of
// the landmarks' component to completion with that table; its
// `expansions_per_cell` counter, expansions over the pairs' landmark bound
// d_L, is the figure the default k was chosen by (docs/model.md).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "sim/alt_planner.hpp"
#include "sim/grid.hpp"
#include "sim/grid_environment.hpp"
#include "sim/landmarks.hpp"
#include "sim/map_file.hpp"
#include "sim/rng.hpp"

namespace {

using namespace courier;

const Grid& maze() {
  static const Grid grid = [] {
    std::ifstream in(COURIER_MAZE_MAP);
    std::stringstream text;
    text << in.rdbuf();
    return parse_map(text.str(), COURIER_MAZE_MAP);
  }();
  return grid;
}

void BM_landmark_table(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Landmarks table(maze(), k);
    bytes = table.memory_bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["table_bytes"] = static_cast<double>(bytes);
}

// 32 pairs of free cells of the landmarks' component, the same for every k.
std::vector<std::pair<Cell, Cell>> pairs(const Landmarks& any) {
  std::vector<Cell> cells;
  for (int y = 0; y < maze().height(); ++y)
    for (int x = 0; x < maze().width(); ++x)
      if (any.distance(0, {x, y}) >= 0) cells.push_back({x, y});
  Rng rng(11);
  std::vector<std::pair<Cell, Cell>> out;
  const auto pick = [&] {
    return cells[static_cast<std::size_t>(rng.uniform() * static_cast<double>(cells.size()))];
  };
  while (out.size() < 32) out.emplace_back(pick(), pick());
  return out;
}

void BM_alt_search(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const auto table = std::make_shared<const Landmarks>(maze(), k);
  const GridEnvironment env(maze());
  const std::vector<std::pair<Cell, Cell>> problems = pairs(*table);
  std::uint64_t expansions = 0;
  double bound = 0;
  for (auto _ : state) {
    expansions = 0;
    bound = 0;
    for (const auto& [from, to] : problems) {
      AltAStar search(env, table, from, to);
      while (search.step(UINT64_MAX) == Outcome::interrupted) {
      }
      expansions += search.work_done();
      bound += table->lower_bound(from, to);
    }
  }
  state.counters["expansions_per_cell"] = static_cast<double>(expansions) / bound;
}

}  // namespace

BENCHMARK(BM_landmark_table)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_alt_search)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
