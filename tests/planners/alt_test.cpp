// The path planner "alt" (sim/alt_planner.hpp): A* with the landmark bound,
// checked on the Moving AI benchmark problems against BFS (sim/bfs.hpp):
// complete paths optimal and valid, interrupted paths valid walks to a state
// of optimal g, never more expansions than A* with Manhattan and far fewer
// on the maze; the registry, the scenario key `planning.landmarks` and a run
// driving it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sim/alt_planner.hpp"
#include "sim/bfs.hpp"
#include "sim/grid_environment.hpp"
#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "sim/path_planner.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

using namespace courier;
namespace fs = std::filesystem;

constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

// Under the sanitizers (tools/test sets COURIER_SANITIZED=1), 10x fewer.
int reduced(int count) {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s != nullptr && std::string_view(s) == "1" ? std::max(1, count / 10) : count;
}

fs::path data(const std::string& name) { return fs::path(COURIER_DATA_DIR) / "movingai" / name; }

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

// `count` problems of a .scen file: its last ones (the longest buckets).
std::vector<ScenProblem> last_problems(const std::string& scen, int count) {
  std::vector<ScenProblem> all = load_scen(data(scen).string());
  REQUIRE(all.size() >= static_cast<std::size_t>(count));
  return {all.end() - count, all.end()};
}

struct Expansions {
  std::uint64_t alt = 0, astar = 0;
};

// Both searches to completion on each problem: alt's path is a walk from
// start to goal of the BFS length, and it expanded no more than A*.
Expansions solve_all(const Grid& grid, const std::vector<ScenProblem>& problems) {
  GridEnvironment env(grid);
  env.attach_landmarks(shared_landmarks(grid, kDefaultLandmarks));
  Expansions total;
  for (const ScenProblem& p : problems) {
    CAPTURE(p.start.x);
    CAPTURE(p.start.y);
    CAPTURE(p.goal.x);
    CAPTURE(p.goal.y);
    AltAStar alt(env, p.start, p.goal);
    REQUIRE(alt.step(kAll) == Outcome::complete);
    const std::vector<Cell> path = alt.best_path();
    REQUIRE(is_walk_from(grid, path, p.start));
    CHECK(path.back() == p.goal);
    CHECK(moves(path) == bfs_distance(grid, p.start, p.goal));
    CHECK(alt.best_cost() == moves(path));
    GridAStar astar(env, p.start, p.goal);
    REQUIRE(astar.step(kAll) == Outcome::complete);
    CHECK(moves(astar.best_path()) == moves(path));
    CHECK(alt.work_done() <= astar.work_done());
    total.alt += alt.work_done();
    total.astar += astar.work_done();
  }
  return total;
}

}  // namespace

TEST_CASE("alt's paths are optimal, and it expands no more than A*, on every Moving AI map") {
  // Evenly spread problems of every .scen file, as astar_test takes them.
  std::map<std::string, std::vector<ScenProblem>> by_map;
  for (const auto& entry : fs::recursive_directory_iterator(data("")))
    if (entry.path().extension() == ".scen") {
      const std::vector<ScenProblem> problems = load_scen(entry.path().string());
      by_map[(entry.path().parent_path() / problems.front().map).string()] = problems;
    }
  REQUIRE(by_map.size() >= 30);
  const int per_map = reduced(5);
  for (const auto& [map, problems] : by_map) {
    CAPTURE(map);
    std::vector<ScenProblem> chosen;
    for (int k = 0; k < per_map; ++k)
      chosen.push_back(problems[(problems.size() - 1) * static_cast<std::size_t>(k) /
                                static_cast<std::size_t>(std::max(1, per_map - 1))]);
    solve_all(load_map(map), chosen);
  }
}

TEST_CASE("on the maze, den312d and 32room_000 alt expands far fewer states for the same paths") {
  // The 20 longest problems of each (2 under the sanitizers). Measured
  // ratios (A* over alt, k = 16, 200 problems) are in docs/model.md; here
  // only that alt expands strictly fewer on the maze, where Manhattan is
  // weakest.
  const int count = reduced(20);
  for (const char* name : {"maze/maze512-32-9.map", "dao/den312d.map", "room/32room_000.map"}) {
    CAPTURE(name);
    const Grid grid = load_map(data(name).string());
    const Expansions e = solve_all(grid, last_problems(std::string(name) + ".scen", count));
    MESSAGE(std::string(name), ": A* ", e.astar, " expansions, alt ", e.alt);
    CHECK(e.alt <= e.astar);
    if (std::string_view(name).starts_with("maze")) CHECK(e.alt < e.astar);
  }
}

TEST_CASE("interrupted, alt answers with a walk from the start to a state of optimal g") {
  const Grid grid = load_map(data("maze/maze512-32-9.map").string());
  GridEnvironment env(grid);
  env.attach_landmarks(shared_landmarks(grid, 8));
  for (const ScenProblem& p : last_problems("maze/maze512-32-9.map.scen", reduced(20))) {
    const std::vector<int> from_start = bfs_distances(grid, p.start);
    AltAStar alt(env, p.start, p.goal);
    std::uint64_t asked = 0;
    for (const std::uint64_t budget : {0, 1, 6, 50, 500, 5000, 50000}) {
      CAPTURE(asked);
      alt.step(budget);
      asked += budget;
      const std::vector<Cell> path = alt.best_path();
      REQUIRE(is_walk_from(grid, path, p.start));
      CHECK(alt.best_cost() == moves(path));
      if (path.back() != p.goal) CHECK(moves(path) == from_start[grid.index(path.back())]);
      if (alt.done()) break;
    }
  }
}

TEST_CASE("alt is registered, reads the attached table, and builds the default without one") {
  const NamedPathPlanner* alt = find_path_planner("alt");
  REQUIRE(alt != nullptr);
  CHECK(alt->landmarks);
  CHECK(!find_path_planner("astar")->landmarks);
  const Grid grid = load_map(data("dao/den312d.map").string());
  const ScenProblem p = last_problems("dao/den312d.map.scen", 1).front();
  const GridEnvironment bare(grid);
  GridEnvironment attached(grid);
  attached.attach_landmarks(world_landmarks(grid, std::nullopt));
  GridEnvironment fewer(grid);
  fewer.attach_landmarks(world_landmarks(grid, 2));
  const auto a = alt->make(bare, p.start, p.goal), b = alt->make(attached, p.start, p.goal),
             c = alt->make(fewer, p.start, p.goal);
  for (PathSearch* s : {a.get(), b.get(), c.get()}) REQUIRE(s->step(kAll) == Outcome::complete);
  // The default table is the one attached: the same search, step for step.
  CHECK(a->work_done() == b->work_done());
  CHECK(a->best_path() == b->best_path());
  // Fewer landmarks: a weaker bound, as many moves.
  CHECK(c->work_done() >= b->work_done());
  CHECK(c->best_path().size() == b->best_path().size());
  CHECK_THROWS_AS(attached.attach_landmarks(shared_landmarks(Grid(8, 8), 4)),
                  std::invalid_argument);
}

namespace {

std::string maze_scenario(const std::string& planner, const std::string& planning) {
  return "world: {map: " + data("maze/maze512-32-9.map").string() +
         "}\nseed: 3\ndeliveries: 6\nscheduler: plan-first\nplanner: " + planner +
         "\nplanning: {expansion_cost: 0.001" + planning +
         "}\nprofile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n";
}

}  // namespace

TEST_CASE("planning.landmarks: read, checked, and the run's table") {
  const Scenario defaulted = parse_scenario(maze_scenario("alt", ""), "s.yaml");
  CHECK(!defaulted.landmarks);
  CHECK(parse_scenario(maze_scenario("alt", ", landmarks: 8"), "s.yaml").landmarks == 8);
  CHECK(parse_scenario(maze_scenario("astar", ", landmarks: 0"), "s.yaml").landmarks == 0);
  const auto error = [](const std::string& text) {
    try {
      parse_scenario(text, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // astar takes them too: they set the legs' metric (scenario_metric.hpp).
  CHECK(parse_scenario(maze_scenario("astar", ", landmarks: 8"), "s.yaml").landmarks == 8);
  CHECK(error(maze_scenario("alt", ", landmarks: 65")).find("s.yaml:6") != std::string::npos);
  CHECK(error(maze_scenario("alt", ", landmarks: -1")).find("s.yaml:6") != std::string::npos);
  CHECK(error(maze_scenario("alt", ", landmarks: many")).find("s.yaml:6") != std::string::npos);

  // The run attaches the world's table and plans with it: every leg
  // planned to completion, as many cells as A*, fewer expansions in all.
  const auto run_of = [](const Scenario& s) {
    auto run = prepare_run(s);
    run->execution->run();
    REQUIRE(run->execution->violations().empty());
    return run;
  };
  const auto alt = run_of(parse_scenario(maze_scenario("alt", ", landmarks: 8"), "s.yaml"));
  const auto astar = run_of(parse_scenario(maze_scenario("astar", ""), "s.yaml"));
  REQUIRE(alt->execution->legs().size() == astar->execution->legs().size());
  std::uint64_t alt_total = 0, astar_total = 0;
  for (std::size_t i = 0; i < alt->execution->legs().size(); ++i) {
    const LegRecord &x = alt->execution->legs()[i], &y = astar->execution->legs()[i];
    CHECK(x.path_complete);
    CHECK(y.path_complete);
    CHECK(x.planned_cells == y.planned_cells);
    CHECK(x.expansions <= y.expansions);
    alt_total += x.expansions;
    astar_total += y.expansions;
  }
  CHECK(alt_total < astar_total);
  CHECK(shared_landmarks(alt->world.grid, 8)->count() == 8);
}
