// The path-planner plug-in (sim/path_planner.hpp) and its worked example,
// weighted A* (tools/examples/weighted_astar): the anytime contract through
// the type-erased interface, w = 1 being exactly A*, w = 2 trading path
// length for expansions, and the execution, run and compare driving it.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "../cli/cli_support.hpp"
#include "../scratch_dir.hpp"
#include "sim/bfs.hpp"
#include "sim/path_planner.hpp"
#include "sim/world_generator.hpp"
#include "tools/examples/register_examples.hpp"
#include "tools/examples/weighted_astar.hpp"
#include "tools/io/json.hpp"

namespace courier {
namespace {

using examples::weighted_astar_planner;
using testing::run_courier;

struct Registered {
  Registered() { examples::register_examples(); }
} registered;

constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

// Legs between consecutive locations of a few standard worlds.
template <class Visit>
void for_each_leg(Visit&& visit) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const World w = random_world(64, 64, 0.2, 6, seed);
    const GridEnvironment env(w.grid);
    Cell from = w.start;
    for (const Cell to : w.deliveries) {
      visit(w.grid, env, from, to);
      from = to;
    }
  }
}

void check_path(const Grid& grid, const std::vector<Cell>& path, Cell from, Cell to) {
  REQUIRE(!path.empty());
  CHECK(path.front() == from);
  CHECK(path.back() == to);
  for (std::size_t i = 1; i < path.size(); ++i) {
    CHECK(manhattan(path[i - 1], path[i]) == 1);
    CHECK(grid.free(path[i]));
  }
}

TEST_CASE("weight 1 is exactly A*: the same expansions and paths, budget by budget") {
  const PathPlanner astar = astar_planner();
  const PathPlanner weighted = weighted_astar_planner(1.0);
  for_each_leg([&](const Grid&, const GridEnvironment& env, Cell from, Cell to) {
    auto a = astar(env, from, to);
    auto b = weighted(env, from, to);
    for (const std::uint64_t budget : {0, 3, 10, 40}) {
      a->step(budget);
      b->step(budget);
      CHECK(a->work_done() == b->work_done());
      CHECK(a->best_path() == b->best_path());
    }
    a->step(kAll);
    b->step(kAll);
    CHECK(b->outcome() == Outcome::complete);
    CHECK(a->best_path() == b->best_path());
  });
}

TEST_CASE("weighted A* keeps the anytime contract through PathSearch") {
  const PathPlanner planner = weighted_astar_planner(2.0);
  for_each_leg([&](const Grid& grid, const GridEnvironment& env, Cell from, Cell to) {
    auto whole = planner(env, from, to);
    auto parts = planner(env, from, to);
    whole->step(25);
    parts->step(10);
    parts->step(15);
    CHECK(whole->work_done() == parts->work_done());  // resumable, exact work
    CHECK(whole->best_path() == parts->best_path());
    CHECK(whole->work_done() <= 25);
    const std::vector<Cell> partial = whole->best_path();
    if (!partial.empty()) CHECK(partial.front() == from);  // a prefix from the start
    whole->step(0);
    CHECK(whole->best_path() == partial);  // step(0) does nothing
    whole->step(kAll);
    CHECK(whole->done());
    CHECK(whole->outcome() == Outcome::complete);
    check_path(grid, whole->best_path(), from, to);
    const std::uint64_t work = whole->work_done();
    whole->step(100);
    CHECK(whole->work_done() == work);  // done: nothing changes
  });
}

TEST_CASE("w = 2 expands fewer states than A* for paths no shorter than optimal") {
  const PathPlanner astar = astar_planner();
  const PathPlanner weighted = weighted_astar_planner(2.0);
  std::uint64_t astar_work = 0, weighted_work = 0;
  std::size_t optimal = 0, found = 0;
  for_each_leg([&](const Grid& grid, const GridEnvironment& env, Cell from, Cell to) {
    auto a = astar(env, from, to);
    auto b = weighted(env, from, to);
    a->step(kAll);
    b->step(kAll);
    astar_work += a->work_done();
    weighted_work += b->work_done();
    const auto shortest = static_cast<std::size_t>(bfs_distance(grid, from, to));
    CHECK(a->best_path().size() - 1 == shortest);
    CHECK(b->best_path().size() - 1 >= shortest);
    CHECK(b->best_path().size() - 1 <= 2 * shortest);  // w-admissible: at most w times optimal
    optimal += shortest;
    found += b->best_path().size() - 1;
  });
  CHECK(weighted_work < astar_work);
  CHECK(found >= optimal);
  MESSAGE("A* " << astar_work << " expansions; weighted A* (w = 2) " << weighted_work << ", paths "
                << found << " cells against " << optimal << " optimal");
}

TEST_CASE("bad weights and registrations are refused") {
  CHECK_THROWS_AS(weighted_astar_planner(0.5), std::invalid_argument);
  CHECK_THROWS_WITH_AS(register_path_planner({"weighted-astar", "again", astar_planner()}),
                       doctest::Contains("exists already"), std::invalid_argument);
  CHECK_THROWS_AS(register_path_planner({"a b", "bad name", astar_planner()}),
                  std::invalid_argument);
  CHECK_THROWS_AS(register_path_planner({"no-make", "none", nullptr}), std::invalid_argument);
  CHECK(find_path_planner("astar") != nullptr);
  CHECK(path_planner_list() == "astar, alt, weighted-astar");
}

std::filesystem::path corridor_with(const std::string& planner) {
  const std::string text =
      testing::read_file(COURIER_SOURCE_DIR "/scenarios/examples/corridor.yaml");
  static const testing::ScratchDir dir("courier_path_planner_test");
  return dir.write("planner_" + planner + ".yaml", text + "\nplanner: " + planner + "\n");
}

TEST_CASE("the execution drives the scenario's planner: run, and compare beside A*") {
  const auto astar = run_courier({"run", corridor_with("astar").string(), "--json"});
  const auto weighted = run_courier({"run", corridor_with("weighted-astar").string(), "--json"});
  REQUIRE(astar.status == 0);
  REQUIRE(weighted.status == 0);
  const Json a = Json::parse(astar.out), w = Json::parse(weighted.out);
  CHECK(w["simulation"]["violations"].empty());
  // Each planner plans with its own calibration (`profile: auto` measures the
  // scenario's planner), and expands differently.
  CHECK(a["predicted_completion"] != w["predicted_completion"]);
  std::uint64_t ea = 0, ew = 0;
  for (const Json& leg : a["simulation"]["legs"]) ea += leg["expansions"].get<std::uint64_t>();
  for (const Json& leg : w["simulation"]["legs"]) ew += leg["expansions"].get<std::uint64_t>();
  CHECK(ea != ew);
  // The default corridor has no planner key: it is A*, byte for byte.
  const auto plain =
      run_courier({"run", COURIER_SOURCE_DIR "/scenarios/examples/corridor.yaml", "--json"});
  CHECK(plain.out == astar.out);

  const auto bad = run_courier({"run", corridor_with("dijkstra").string()});
  CHECK(bad.status == 2);
  CHECK(bad.err.find("unknown path planner 'dijkstra'") != std::string::npos);
  CHECK(bad.err.find("astar, alt, weighted-astar") != std::string::npos);
}

TEST_CASE("calibrate measures a registered planner: its own profile, keyed by its name") {
  const std::vector<std::string> base{
      "calibrate",     "--legs",    "96", "--tour-trials", "2", "--max-locations", "5",
      "--no-progress", "--threads", "1"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> v = base;
    v.insert(v.end(), more.begin(), more.end());
    return v;
  };
  const auto astar = run_courier(with({}));
  const auto named = run_courier(with({"--planner", "astar"}));
  const auto weighted = run_courier(with({"--planner", "weighted-astar"}));
  REQUIRE(astar.status == 0);
  REQUIRE(weighted.status == 0);
  CHECK(named.out == astar.out);
  // Weighted A* completes with fewer expansions: another profile.
  CHECK(weighted.out != astar.out);
  const auto bad = run_courier(with({"--planner", "dijkstra"}));
  CHECK(bad.status == 2);
  CHECK(bad.err.find("unknown path planner 'dijkstra'") != std::string::npos);
}

}  // namespace
}  // namespace courier
