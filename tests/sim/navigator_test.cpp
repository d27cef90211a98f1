// The fallback navigator: arrives exactly when the goal is reachable, moves
// only to free 4-adjacent cells, never loops (a (cell, heading, mode) loop
// detector), and the pitfalls of docs/reference-figures.md as tiny maps.
#include "sim/navigator.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "sim/bfs.hpp"
#include "sim/map_file.hpp"
#include "sim/motion_model.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"
#include "tools/scenario/map_files.hpp"

using namespace courier;

namespace {

// Fewer instances under ASan/UBSan (tools/test sets the variable).
bool sanitized() {
  const char* flag = std::getenv("COURIER_SANITIZED");
  return flag != nullptr && std::string(flag) == "1";
}
int scaled(int count) { return sanitized() ? count / 10 : count; }

// '#' blocked, anything else free; 'S' start, 'G' goal, 'X' a blocked goal.
struct Picture {
  Grid grid;
  Cell start;
  Cell goal;
};

Picture picture(const std::vector<std::string>& rows) {
  Picture p{Grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size())), {}, {}};
  for (int y = 0; y < p.grid.height(); ++y) {
    for (int x = 0; x < p.grid.width(); ++x) {
      const char c = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      if (c == '#' || c == 'X') p.grid.set_blocked({x, y}, true);
      if (c == 'S') p.start = {x, y};
      if (c == 'G' || c == 'X') p.goal = {x, y};
    }
  }
  return p;
}

// A run stepped through the incremental API, checking every move:
//  - it enters a free, 4-adjacent cell, and the accessors agree with it;
//  - greedy moves lower the distance to the goal by one (no oscillation),
//    and no greedy (cell, heading) state ever repeats;
//  - hit points get strictly closer to the goal (the progress measure that
//    rules out loops between episodes);
//  - within one hit's episode, the rule searches the contour in sides of
//    doubling reach, retracing each side before the next: a
//    (cell, heading, hand) state occurs at most once per side searched, plus
//    once when the last side wraps round the whole contour, and the number
//    of sides is logarithmic in the episode's length.
struct CheckedRun {
  std::size_t steps = 0;
  std::size_t wall_steps = 0;
  bool arrived = false;
  bool failed = false;
  std::string problem;  // empty when every check held
  std::vector<Cell> path;
};

CheckedRun checked_run(const Grid& grid, Cell from, Cell goal, NavigatorOptions options,
                       std::size_t step_limit) {
  CheckedRun out;
  Navigator nav(grid, from, goal, options);
  out.path.push_back(from);
  std::set<std::tuple<std::size_t, int>> greedy_states;
  std::map<std::tuple<std::size_t, int, int>, int> wall_states;  // this episode's
  std::size_t hits = 0;
  int last_hit_distance = manhattan(from, goal) + 1;
  std::size_t sides = 0;
  std::size_t episode_steps = 0;
  NavigatorMode last_mode = NavigatorMode::greedy;
  auto fail = [&](const std::string& what) {
    if (out.problem.empty()) out.problem = what + " at step " + std::to_string(out.steps);
  };
  while (out.steps < step_limit && out.problem.empty()) {
    const Cell before = nav.position();
    const std::optional<Cell> next = nav.next();
    if (!next) break;
    ++out.steps;
    out.path.push_back(*next);
    const Cell move{next->x - before.x, next->y - before.y};
    const int heading =
        static_cast<int>(std::find(kMoves.begin(), kMoves.end(), move) - kMoves.begin());
    if (manhattan(before, *next) != 1) fail("a move that is not 4-adjacent");
    if (!grid.free(*next)) fail("a move into a blocked cell");
    if (nav.position() != *next || nav.steps() != out.steps) fail("accessors disagree");
    const NavigatorMode mode = nav.mode();
    if (nav.wall_following() != (mode != NavigatorMode::greedy)) fail("wall_following() wrong");
    if (mode == NavigatorMode::greedy) {
      if (manhattan(*next, goal) != manhattan(before, goal) - 1) fail("a greedy move away");
      if (!greedy_states.insert({grid.index(*next), heading}).second) fail("greedy state repeats");
    } else {
      ++out.wall_steps;
      if (nav.hits() != hits) {  // a new hit point: `before`
        hits = nav.hits();
        if (manhattan(before, goal) >= last_hit_distance) fail("a hit point no closer");
        last_hit_distance = manhattan(before, goal);
        wall_states.clear();
        sides = 1;
        episode_steps = 0;
      } else if (mode != last_mode) {
        ++sides;
      }
      ++episode_steps;
      const int count = ++wall_states[{grid.index(*next), heading, static_cast<int>(mode)}];
      if (static_cast<std::size_t>(count) > sides + 1) fail("a wall-following state repeats");
      if (options.first_budget > 0) {
        const double bound =
            3 + std::log2(1 + static_cast<double>(episode_steps) / options.first_budget);
        if (static_cast<double>(sides) > bound) fail("too many sides in one episode");
      } else if (sides > 2) {
        fail("more than two sides without a budget");
      }
    }
    last_mode = mode;
  }
  if (nav.wall_steps() != out.wall_steps) fail("wall_steps() disagrees");
  out.arrived = nav.arrived();
  out.failed = nav.failed();
  if (out.arrived && out.failed) fail("both arrived and failed");
  if ((out.arrived || out.failed) && nav.next().has_value()) fail("moved after the end");
  return out;
}

// A uniformly random free cell (the grid must have one).
Cell random_free_cell(const Grid& grid, Rng& rng) {
  for (;;) {
    const Cell c{rng.between(0, grid.width() - 1), rng.between(0, grid.height() - 1)};
    if (grid.free(c)) return c;
  }
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  return values[i];
}

}  // namespace

TEST_CASE(
    "on 10,000 random standard worlds the navigator arrives exactly when BFS reaches the goal") {
  const int worlds = scaled(10000);
  int reachable = 0;
  int unreachable = 0;
  for (int w = 0; w < worlds; ++w) {
    const Grid grid = random_grid(64, 64, kStandardDensity, 1000 + static_cast<std::uint64_t>(w));
    Rng rng(77 + static_cast<std::uint64_t>(w));
    const Cell from = random_free_cell(grid, rng);
    const Cell goal = random_free_cell(grid, rng);
    const bool reaches = bfs_distance(grid, from, goal) >= 0;
    // Bounded: a loop would run into the limit and neither arrive nor fail.
    const CheckedRun run = checked_run(grid, from, goal, {}, 16 * grid.size());
    INFO("world seed ", 1000 + w, " from ", from.x, ",", from.y, " to ", goal.x, ",", goal.y);
    REQUIRE(run.problem == "");
    REQUIRE(run.arrived == reaches);
    REQUIRE(run.failed == !reaches);
    (reaches ? reachable : unreachable) += 1;
  }
  // Both outcomes were exercised (about 0.6% of uniform pairs are cut off).
  CHECK(reachable > worlds * 9 / 10);
  CHECK(unreachable > 0);
}

TEST_CASE("every option combination keeps the guarantees on random worlds") {
  const int worlds = scaled(2000);
  for (const Hand hand : {Hand::left, Hand::right}) {
    for (const std::size_t budget : {std::size_t{0}, std::size_t{4}, std::size_t{64}}) {
      for (const bool edge : {false, true}) {
        const NavigatorOptions options{hand, budget, edge};
        for (int w = 0; w < worlds; ++w) {
          const Grid grid = random_grid(32, 32, 0.3, 9000 + static_cast<std::uint64_t>(w));
          Rng rng(5 + static_cast<std::uint64_t>(w));
          const Cell from = random_free_cell(grid, rng);
          const Cell goal = random_free_cell(grid, rng);
          const bool reaches = bfs_distance(grid, from, goal) >= 0;
          const CheckedRun run = checked_run(grid, from, goal, options, 64 * grid.size());
          INFO("hand ", static_cast<int>(hand), " budget ", budget, " edge ", edge, " seed ",
               9000 + w);
          REQUIRE(run.problem == "");
          REQUIRE(run.arrived == reaches);
          REQUIRE(run.failed == !reaches);
        }
      }
    }
  }
}

TEST_CASE("on standard worlds the mean path is about 1.34 d and the 99th percentile under 3.5 d") {
  // The standard generator's pairs (start and first delivery of
  // random_world). Measured on 20,000: mean 1.340, p99 3.16, all arriving.
  const int worlds = scaled(10000);
  std::vector<double> ratios;
  for (int w = 0; w < worlds; ++w) {
    const World world =
        random_world(64, 64, kStandardDensity, 1, 5000 + static_cast<std::uint64_t>(w));
    const NavigatorRun run = navigate(world.grid, world.start, world.deliveries[0], {}, 1000000);
    REQUIRE(run.arrived);
    REQUIRE(run.path.size() == run.steps + 1);
    ratios.push_back(static_cast<double>(run.steps) / manhattan(world.start, world.deliveries[0]));
  }
  CHECK(mean(ratios) > 1.25);
  CHECK(mean(ratios) < 1.45);
  CHECK(quantile(ratios, 0.99) < 3.5);
}

TEST_CASE(
    "the default motion model gives the paper's unplanned time ratio b = 3 on standard worlds") {
  const MotionModel model;
  const double v = 2.0;
  const int worlds = scaled(10000);
  std::vector<double> ratios;
  for (int w = 0; w < worlds; ++w) {
    const World world =
        random_world(64, 64, kStandardDensity, 1, 5000 + static_cast<std::uint64_t>(w));
    const NavigatorRun run = navigate(world.grid, world.start, world.deliveries[0], {}, 1000000);
    REQUIRE(run.arrived);
    const double d = manhattan(world.start, world.deliveries[0]);
    ratios.push_back(model.unplanned_time(run.steps, run.wall_steps, v) / (d / v));
  }
  CHECK(mean(ratios) == doctest::Approx(3.0).epsilon(0.05));
}

TEST_CASE("unplanned time is cells over the reduced speed, wall following optionally slower") {
  const MotionModel model{0.5, 0.25};
  // 6 greedy cells at 1 / (2 * 0.5) s, 4 wall cells at 4 times that.
  CHECK(model.unplanned_time(10, 4, 2.0) == doctest::Approx(22.0));
  CHECK(MotionModel{}.unplanned_time(3, 0, 1.0) == doctest::Approx(3.0 / 0.4465));
}

namespace {

// Every `stride`-th pair of a Moving AI scenario file (pairs with d = 0
// skipped), run with the default navigator; each must arrive within
// `factor` * BFS distance + `constant` steps.
void check_benchmark(const std::string& relative, std::size_t stride, double factor,
                     double constant) {
  const std::string path = std::string(COURIER_DATA_DIR) + "/movingai/" + relative;
  const Grid grid = load_map(path);
  const std::vector<ScenProblem> problems = load_scen(path + ".scen");
  REQUIRE(problems.size() > 1000);
  std::size_t runs = 0;
  for (std::size_t i = 0; i < problems.size(); i += stride) {
    const ScenProblem& p = problems[i];
    if (p.start == p.goal) continue;
    const int shortest = bfs_distance(grid, p.start, p.goal);
    REQUIRE(shortest > 0);  // Moving AI pairs never cut corners, so 4-connected too
    const auto limit = static_cast<std::size_t>(factor * shortest + constant);
    const CheckedRun run = checked_run(grid, p.start, p.goal, {}, limit);
    INFO(relative, " problem ", i, ": BFS ", shortest, ", ", run.steps, " steps");
    REQUIRE(run.problem == "");
    REQUIRE(run.arrived);
    ++runs;
  }
  CHECK(runs > 10);
}

}  // namespace

// Bounds with margin over every pair of the files (measured on all of
// them: 8room max 10.1 x BFS, 32room max 12.8 x BFS, maze max 66.1 x BFS).
TEST_CASE("8room pairs arrive within 16 x BFS distance + 64") {
  check_benchmark("room/8room_000.map", sanitized() ? 40 : 10, 16, 64);
}

TEST_CASE("32room pairs arrive within 16 x BFS distance + 64") {
  check_benchmark("room/32room_000.map", sanitized() ? 40 : 10, 16, 64);
}

TEST_CASE("maze pairs arrive within 100 x BFS distance + 2000") {
  check_benchmark("maze/maze512-32-9.map", sanitized() ? 160 : 40, 100, 2000);
}

TEST_CASE("the navigator is deterministic") {
  const World world = random_world(64, 64, kStandardDensity, 1, 42);
  const NavigatorRun a = navigate(world.grid, world.start, world.deliveries[0], {}, 100000);
  const NavigatorRun b = navigate(world.grid, world.start, world.deliveries[0], {}, 100000);
  CHECK(a.path == b.path);
  CHECK(a.wall_steps == b.wall_steps);
  CHECK(a.arrived);
}

TEST_CASE("a robot at its goal has arrived and does not move") {
  const Grid grid(4, 4);
  Navigator nav(grid, {1, 2}, {1, 2});
  CHECK(nav.arrived());
  CHECK_FALSE(nav.failed());
  CHECK_FALSE(nav.next().has_value());
  CHECK(nav.steps() == 0);
  CHECK(nav.position() == Cell{1, 2});
}

TEST_CASE("on an open grid the navigator walks a shortest path without wall following") {
  const Grid grid(10, 10);
  const CheckedRun run = checked_run(grid, {1, 8}, {7, 2}, {}, 1000);
  CHECK(run.problem == "");
  CHECK(run.arrived);
  CHECK(run.steps == 12);
  CHECK(run.wall_steps == 0);
}

TEST_CASE("the worked example of the header walks the stated path") {
  const Picture p = picture({
      "..G..",
      ".###.",
      ".....",
      "..S..",
  });
  const CheckedRun run = checked_run(p.grid, p.start, p.goal, {}, 100);
  const std::vector<Cell> want{{2, 3}, {2, 2}, {3, 2}, {4, 2}, {4, 1}, {4, 0}, {3, 0}, {2, 0}};
  CHECK(run.problem == "");
  CHECK(run.path == want);
  CHECK(run.wall_steps == 5);
}

TEST_CASE("a pocket opening away from the goal is left for good") {
  // Greedy east is blocked inside the pocket; a rule without memory leaves
  // by the west opening, sees a free goal-ward step and walks back in.
  const Picture p = picture({
      "............",
      "..######....",
      ".......#....",
      "...S...#..G.",
      ".......#....",
      "..######....",
      "............",
  });
  const CheckedRun run = checked_run(p.grid, p.start, p.goal, {}, 1000);
  CHECK(run.problem == "");
  CHECK(run.arrived);
  CHECK(run.steps <= 2 * static_cast<std::size_t>(bfs_distance(p.grid, p.start, p.goal)));
}

TEST_CASE("a wall touching the map edge is searched back the other way, not round the border") {
  // 30 x 30, a wall along row 3 from x = 4 to the east edge, the goal at
  // (10, 1) above it, the start at (10, 5) below. The left hand first
  // follows the wall east to the edge; without the turn back at the edge it
  // walks the whole border round to the wall's west end.
  std::vector<std::string> rows(30, std::string(30, '.'));
  rows[1][10] = 'G';
  rows[3].replace(4, 26, 26, '#');  // from x = 4 to the east edge
  rows[5][10] = 'S';
  const Picture p = picture(rows);
  const int shortest = bfs_distance(p.grid, p.start, p.goal);
  const CheckedRun turning = checked_run(p.grid, p.start, p.goal, {Hand::left, 0, true}, 10000);
  const CheckedRun bordering = checked_run(p.grid, p.start, p.goal, {Hand::left, 0, false}, 10000);
  REQUIRE(turning.problem == "");
  REQUIRE(bordering.problem == "");
  CHECK(turning.arrived);
  CHECK(bordering.arrived);
  CHECK(turning.steps <= 4 * static_cast<std::size_t>(shortest));
  CHECK(bordering.steps > turning.steps + 50);  // the east, south and west sides: 84
  // The default (budgeted) search also finds the short way.
  const CheckedRun standard = checked_run(p.grid, p.start, p.goal, {}, 10000);
  CHECK(standard.arrived);
  CHECK(standard.steps <= 4 * static_cast<std::size_t>(shortest));
}

TEST_CASE("blocked cells touching only at a corner are one wall") {
  // The diagonal cuts the grid in two for 4-connected moves.
  const Picture closed = picture({
      "S....#",
      "....#.",
      "...#..",
      "..#...",
      ".#....",
      "#....G",
  });
  const CheckedRun cut = checked_run(closed.grid, closed.start, closed.goal, {}, 10000);
  CHECK(cut.problem == "");
  CHECK(cut.failed);
  // With one gap the robot goes through the gap, never between corners.
  const Picture open = picture({
      "S....#",
      "....#.",
      "......",
      "..#...",
      ".#....",
      "#....G",
  });
  const CheckedRun through = checked_run(open.grid, open.start, open.goal, {}, 10000);
  CHECK(through.problem == "");
  CHECK(through.arrived);
  CHECK(std::find(through.path.begin(), through.path.end(), Cell{3, 2}) != through.path.end());
}

TEST_CASE("a goal inside a ring of corner-touching cells is reported unreachable") {
  const Picture p = picture({
      "S........",
      "....#....",
      "...#.#...",
      "..#.G.#..",
      "...#.#...",
      "....#....",
      ".........",
  });
  const CheckedRun run = checked_run(p.grid, p.start, p.goal, {}, 10000);
  CHECK(run.problem == "");
  CHECK(run.failed);
  CHECK_FALSE(run.arrived);
}

TEST_CASE("unreachable goals are reported as failures in bounded steps") {
  const std::vector<std::vector<std::string>> maps = {
      {// goal boxed in
       "S.........", "..........", "...#####..", "...#...#..", "...#.G.#..", "...#...#..",
       "...#####..", ".........."},
      {// goal boxed in against the map corner
       "S.........", "..........", "..........", "......####", "......#...", "......#..G"},
      {// robot boxed in
       "..........", ".####.....", ".#S.#.....", ".#..#.....", ".####....G"},
      {// goal itself blocked
       "S.........", "..........", "......X...", ".........."},
  };
  for (const auto& rows : maps) {
    const Picture p = picture(rows);
    for (const NavigatorOptions options :
         {NavigatorOptions{}, NavigatorOptions{Hand::right, 0, false}}) {
      const CheckedRun run = checked_run(p.grid, p.start, p.goal, options, 16 * p.grid.size());
      INFO(rows[0]);
      CHECK(run.problem == "");
      CHECK(run.failed);
      CHECK_FALSE(run.arrived);
    }
  }
}

TEST_CASE("a robot with no free neighbour fails at once") {
  const Picture p = picture({".#..", "#S#.", ".#.G"});
  Navigator nav(p.grid, p.start, p.goal);
  CHECK_FALSE(nav.next().has_value());
  CHECK(nav.failed());
  CHECK(nav.steps() == 0);
}
