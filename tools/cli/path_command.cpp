// courier path WORLD --from X,Y --to X,Y [--expansions N] [--json]
// One anytime A* search, complete or interrupted after N expansions.
// courier path MAP --scen FILE.scen: Moving AI's problems against their
// published (octile) optima and against BFS.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "planners/astar.hpp"
#include "sim/ascii_render.hpp"
#include "sim/bfs.hpp"
#include "sim/grid_environment.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/json.hpp"
#include "tools/io/log.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/world_source.hpp"

namespace courier {
namespace {

struct PathOptions {
  std::string world;
  std::string from;
  std::string to;
  std::optional<std::uint64_t> expansions;
  std::string ties = "larger-g";
  bool json = false;
  std::string scen;
  std::optional<std::size_t> problems;
};

AStarOptions astar_options(const PathOptions& o) {
  AStarOptions options;
  options.ties = o.ties == "smaller-g" ? TieBreak::smaller_g : TieBreak::larger_g;
  return options;
}

// One Moving AI problem solved: our 4-connected A* against BFS and the
// .scen's octile optimum.
struct ScenResult {
  const ScenProblem* problem = nullptr;
  int length = 0;  // A*'s moves
  int bfs = 0;     // BFS's moves: the 4-connected optimum
  std::uint64_t expansions = 0;
};

// Files print 8 decimals; the octile optimum is a lower bound on any
// 4-connected path, and sqrt(2) times it an upper bound on the shortest.
constexpr double kScenTolerance = 1e-4;

bool within_bounds(const ScenResult& r) {
  return r.length + kScenTolerance >= r.problem->optimal_length &&
         r.length <= std::sqrt(2.0) * r.problem->optimal_length + kScenTolerance;
}

// courier path MAP --scen FILE.scen: every problem (or the first N), each
// with A* run to completion.
void run_scen(const PathOptions& o, Streams io) {
  const Grid grid = load_world_grid(o.world);
  const std::vector<ScenProblem> all = load_scen(o.scen);
  const std::size_t count = std::min(all.size(), o.problems.value_or(all.size()));
  const std::string map_name = std::filesystem::path(o.world).filename().string();
  if (!all.empty() && all.front().map != map_name)
    log_warn("{} lists problems for map '{}', not '{}': checking them on {} anyway", o.scen,
             all.front().map, map_name, o.world);
  const GridEnvironment env(grid);
  std::vector<ScenResult> results;
  for (std::size_t k = 0; k < count; ++k) {
    const ScenProblem& p = all[k];
    const std::string where =
        fmt::format("problem {} ({},{} to {},{})", k + 1, p.start.x, p.start.y, p.goal.x, p.goal.y);
    if (p.width != grid.width() || p.height != grid.height())
      throw InputError(o.scen, 0, 0,
                       fmt::format("{} is for a {} x {} map; {} is {} x {}", where, p.width,
                                   p.height, o.world, grid.width(), grid.height()));
    if (grid.blocked(p.start) || grid.blocked(p.goal))
      throw InputError(o.scen, 0, 0, where + " starts or ends on a blocked cell of " + o.world);
    AStar<GridEnvironment> search(env, p.start, p.goal, astar_options(o));
    search.step(std::numeric_limits<std::uint64_t>::max());
    if (search.outcome() != Outcome::complete)
      throw InputError(o.scen, 0, 0, where + ": the goal is unreachable on " + o.world);
    ScenResult r{&p, static_cast<int>(search.best_path().size()) - 1,
                 bfs_distance(grid, p.start, p.goal), search.work_done()};
    if (r.length < p.optimal_length - kScenTolerance)
      throw InputError(o.scen, 0, 0,
                       fmt::format("{}: our 4-connected path of {} moves is shorter than the "
                                   "listed octile optimum {}: the problems do not fit {}",
                                   where, r.length, p.optimal_length, o.world));
    if (r.length != r.bfs)
      throw std::runtime_error(
          fmt::format("{}: A* found {} moves, BFS {}", where, r.length, r.bfs));
    results.push_back(r);
  }

  if (o.json) {
    Json problems = Json::array();
    for (const ScenResult& r : results)
      problems.push_back({{"bucket", r.problem->bucket},
                          {"start", to_json(r.problem->start)},
                          {"goal", to_json(r.problem->goal)},
                          {"octile", r.problem->optimal_length},
                          {"length", r.length},
                          {"bfs", r.bfs},
                          {"expansions", r.expansions}});
    io.out << dump_checked(Json{{"scen", o.scen},
                                {"map", o.world},
                                {"problems", problems},
                                {"within_bounds",
                                 std::all_of(results.begin(), results.end(), within_bounds)}},
                           o.scen)
           << '\n';
    return;
  }
  io.out << fmt::format(
      "{}: {} of {} problems on {} ({} x {}); ours: 4-connected A*, octile: the file's optimum "
      "(diagonals sqrt 2)\n",
      o.scen, count, all.size(), o.world, grid.width(), grid.height());
  io.out << fmt::format("{:>6} {:>8} {:>14} {:>12} {:>18} {:>12}\n", "bucket", "problems",
                        "octile (mean)", "ours (mean)", "ours / octile", "expansions");
  std::size_t i = 0;
  while (i < results.size()) {
    std::size_t j = i;
    double octile = 0, ours = 0, expansions = 0, low = 1e300, high = 0;
    for (; j < results.size() && results[j].problem->bucket == results[i].problem->bucket; ++j) {
      const double ratio = results[j].problem->optimal_length > 0
                               ? results[j].length / results[j].problem->optimal_length
                               : 1.0;
      octile += results[j].problem->optimal_length, ours += results[j].length;
      expansions += static_cast<double>(results[j].expansions);
      low = std::min(low, ratio), high = std::max(high, ratio);
    }
    const auto n = static_cast<double>(j - i);
    io.out << fmt::format("{:>6} {:>8} {:>14.2f} {:>12.2f} {:>8.3f} .. {:<6.3f} {:>12.0f}\n",
                          results[i].problem->bucket, j - i, octile / n, ours / n, low, high,
                          expansions / n);
    i = j;
  }
  const auto outside = std::count_if(results.begin(), results.end(),
                                     [](const ScenResult& r) { return !within_bounds(r); });
  io.out << fmt::format(
      "every path equals BFS's 4-connected optimum; {} of {} within octile <= ours <= sqrt(2) "
      "octile\n",
      results.size() - static_cast<std::size_t>(outside), results.size());
}

void check_cell(const Grid& grid, Cell c, const std::string& option) {
  const std::string at = fmt::format("{} {},{}", option, c.x, c.y);
  if (!grid.in_bounds(c))
    throw InputError("", 0, 0,
                     fmt::format("{} is off the {} x {} map", at, grid.width(), grid.height()));
  if (grid.blocked(c)) throw InputError("", 0, 0, at + " is a blocked cell");
}

void run_path(const PathOptions& o, Streams io) {
  if (!o.scen.empty()) {
    if (!o.from.empty() || !o.to.empty())
      throw InputError("--scen", 0, 0, "give --scen or --from and --to, not both",
                       InputError::Kind::usage);
    return run_scen(o, io);
  }
  if (o.from.empty())
    throw InputError("", 0, 0, "--from is required (or --scen FILE)", InputError::Kind::usage);
  if (o.to.empty())
    throw InputError("", 0, 0, "--to is required (or --scen FILE)", InputError::Kind::usage);
  const Grid grid = load_world_grid(o.world);
  const Cell from = parse_cell_option(o.from, "--from");
  const Cell to = parse_cell_option(o.to, "--to");
  check_cell(grid, from, "--from");
  check_cell(grid, to, "--to");

  const GridEnvironment env(grid);
  AStar<GridEnvironment> search(env, from, to, astar_options(o));
  search.step(o.expansions.value_or(std::numeric_limits<std::uint64_t>::max()));
  if (search.outcome() == Outcome::exhausted)
    throw InputError(o.world, 0, 0,
                     fmt::format("no path from {},{} to {},{}: the goal is unreachable", from.x,
                                 from.y, to.x, to.y));
  const std::vector<Cell> path = search.best_path();
  const bool complete = search.outcome() == Outcome::complete;
  const std::size_t length = path.empty() ? 0 : path.size() - 1;

  if (o.json) {
    Json cells = Json::array();
    for (Cell c : path) cells.push_back(to_json(c));
    io.out << dump_checked(Json{{"complete", complete},
                                {"length", length},
                                {"expansions", search.work_done()},
                                {"manhattan", manhattan(from, to)},
                                {"path", cells}},
                           o.world)
           << '\n';
    return;
  }
  // The text calls a path complete when it reaches the goal, as the search
  // may stop after reaching it and before taking the goal off its open list
  // (which proves it shortest); --json's `complete` is the search's outcome.
  const bool reaches = !path.empty() && path.back() == to;
  io.out << fmt::format("{} path from {},{} to {},{}: {} moves (Manhattan {}), {} expansions{}\n",
                        reaches ? "complete" : "partial", from.x, from.y, to.x, to.y, length,
                        manhattan(from, to), search.work_done(),
                        reaches && !complete ? " (interrupted before proving it shortest)" : "");
  Overlay overlay;
  overlay.path = path;
  overlay.robot = from;
  overlay.goal = to;
  // Crop big maps to the box around start, goal and path, with a margin.
  int x0 = std::min(from.x, to.x), x1 = std::max(from.x, to.x);
  int y0 = std::min(from.y, to.y), y1 = std::max(from.y, to.y);
  for (Cell c : path) {
    x0 = std::min(x0, c.x), x1 = std::max(x1, c.x);
    y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
  }
  constexpr int kMargin = 2;
  x0 = std::max(0, x0 - kMargin), y0 = std::max(0, y0 - kMargin);
  x1 = std::min(grid.width() - 1, x1 + kMargin), y1 = std::min(grid.height() - 1, y1 + kMargin);
  if (x0 > 0 || y0 > 0 || x1 < grid.width() - 1 || y1 < grid.height() - 1)
    io.out << fmt::format("(window x {}..{}, y {}..{})\n", x0, x1, y0, y1);
  io.out << render(grid, overlay, {x0, y0}, x1 - x0 + 1, y1 - y0 + 1);
}

}  // namespace

void add_path_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<PathOptions>();
  CLI::App* cmd = app.add_subcommand(
      "path", "Plan one path with the anytime A* (complete, or interrupted after N expansions)");
  cmd->add_option("world", o->world, "A Moving AI .map file or a grid scenario YAML")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--from", o->from,
                  "Start cell X,Y (x the column, y the row, from 0 top left); required unless "
                  "--scen")
      ->type_name("X,Y");
  cmd->add_option("--to", o->to, "Goal cell X,Y; required unless --scen")->type_name("X,Y");
  cmd->add_option("--scen", o->scen,
                  "Solve every problem of this Moving AI .scen file on WORLD instead, each to "
                  "completion: our 4-connected length against BFS (must be equal) and the file's "
                  "octile optimum (ours must lie in [octile, sqrt(2) octile])")
      ->type_name("FILE");
  cmd->add_option("--problems", o->problems,
                  "With --scen: only the first N problems (default: all)")
      ->type_name("N");
  cmd->add_option("--expansions", o->expansions,
                  "Stop after N node expansions and print the partial path (default: run to "
                  "completion)")
      ->type_name("N");
  const std::vector<std::string> ties{"larger-g", "smaller-g"};
  cmd->add_option("--ties", o->ties, "Ties among equal f: toward larger g (default) or smaller g")
      ->check(one_of(ties))
      ->type_name(choices(ties));
  cmd->add_flag("--json", o->json,
                "Print {complete, length, expansions, manhattan, path} as one JSON object");
  cmd->callback([o, io] { run_path(*o, io); });
}

}  // namespace courier
