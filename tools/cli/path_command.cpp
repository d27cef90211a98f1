// courier path WORLD --from X,Y --to X,Y [--expansions N] [--json]
// One anytime A* search, complete or interrupted after N expansions.
#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "planners/astar.hpp"
#include "sim/ascii_render.hpp"
#include "sim/grid_environment.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/json.hpp"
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
};

void check_cell(const Grid& grid, Cell c, const std::string& option) {
  const std::string at = fmt::format("{} {},{}", option, c.x, c.y);
  if (!grid.in_bounds(c))
    throw InputError("", 0, 0,
                     fmt::format("{} is off the {} x {} map", at, grid.width(), grid.height()));
  if (grid.blocked(c)) throw InputError("", 0, 0, at + " is a blocked cell");
}

void run_path(const PathOptions& o, Streams io) {
  const Grid grid = load_world_grid(o.world);
  const Cell from = parse_cell_option(o.from, "--from");
  const Cell to = parse_cell_option(o.to, "--to");
  check_cell(grid, from, "--from");
  check_cell(grid, to, "--to");

  const GridEnvironment env(grid);
  AStarOptions options;
  options.ties = o.ties == "smaller-g" ? TieBreak::smaller_g : TieBreak::larger_g;
  AStar<GridEnvironment> search(env, from, to, options);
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
  io.out << fmt::format("{} path from {},{} to {},{}: {} moves (Manhattan {}), {} expansions\n",
                        complete ? "complete" : "partial", from.x, from.y, to.x, to.y, length,
                        manhattan(from, to), search.work_done());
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
  cmd->add_option("world", o->world, "A Moving AI .map file or a grid scenario YAML")->required();
  cmd->add_option("--from", o->from, "Start cell X,Y (x the column, y the row, from 0 top left)")
      ->required();
  cmd->add_option("--to", o->to, "Goal cell X,Y")->required();
  cmd->add_option("--expansions", o->expansions,
                  "Stop after N node expansions and print the partial path (default: run to "
                  "completion)");
  cmd->add_option("--ties", o->ties, "Ties among equal f: toward larger g (default) or smaller g")
      ->check(CLI::IsMember({"larger-g", "smaller-g"}));
  cmd->add_flag("--json", o->json,
                "Print {complete, length, expansions, manhattan, path} as one JSON object");
  cmd->callback([o, io] { run_path(*o, io); });
}

}  // namespace courier
