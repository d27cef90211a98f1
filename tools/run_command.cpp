// courier run SCENARIO.yaml: build the scenario's world and simulate it.
#include <fmt/format.h>

#include <numeric>
#include <ostream>

#include "sim/ascii_render.hpp"
#include "sim/bfs.hpp"
#include "sim/input_error.hpp"
#include "sim/world_generator.hpp"
#include "tools/commands.hpp"
#include "tools/json_output.hpp"
#include "tools/scenario.hpp"

namespace courier {
namespace {

struct RunOptions {
  std::string scenario;
  bool json = false;
  std::optional<std::uint64_t> seed;
};

// Figures of the world itself, before any planning.
Json world_summary(const Scenario& s, const World& w) {
  const std::vector<int> labels = component_labels(w.grid);
  Json legs = Json::array();
  long manhattan_total = 0;
  long shortest_total = 0;
  Cell from = w.start;
  for (Cell to : w.deliveries) {
    const int d = manhattan(from, to);
    const int shortest = bfs_distance(w.grid, from, to);
    manhattan_total += d;
    shortest_total += shortest;
    legs.push_back({{"from", to_json(from)}, {"to", to_json(to)}, {"distance", d},
                    {"shortest", shortest}});
    from = to;
  }
  const std::size_t free_cells = w.grid.free_count();
  return {{"scenario", s.name},
          {"seed", s.seed},
          {"world",
           {{"width", w.grid.width()},
            {"height", w.grid.height()},
            {"map", s.world->map_file},
            {"free_cells", free_cells},
            {"blocked_fraction", 1.0 - static_cast<double>(free_cells) /
                                           static_cast<double>(w.grid.size())}}},
          {"start", to_json(w.start)},
          {"deliveries", w.deliveries.size()},
          {"tour_manhattan", manhattan_total},
          {"tour_shortest", shortest_total},
          {"legs", legs}};
}

void print_summary(std::ostream& out, const Json& j, const World& w) {
  out << fmt::format("scenario {} (seed {})\n", j["scenario"].get<std::string>(),
                     j["seed"].get<std::uint64_t>());
  const Json& world = j["world"];
  out << fmt::format("world    {} x {}{}, {} free cells, blocked fraction {:.3f}\n",
                     world["width"].get<int>(), world["height"].get<int>(),
                     world["map"].get<std::string>().empty()
                         ? std::string()
                         : " from " + world["map"].get<std::string>(),
                     world["free_cells"].get<std::size_t>(), world["blocked_fraction"].get<double>());
  out << fmt::format("robot    start ({}, {}), {} deliveries\n", w.start.x, w.start.y,
                     w.deliveries.size());
  out << fmt::format("{:>4}  {:>10}  {:>10}  {:>8}  {:>8}\n", "leg", "from", "to", "d", "shortest");
  int i = 1;
  for (const Json& leg : j["legs"]) {
    auto cell = [](const Json& c) { return fmt::format("({},{})", c[0].get<int>(), c[1].get<int>()); };
    out << fmt::format("{:>4}  {:>10}  {:>10}  {:>8}  {:>8}\n", i++, cell(leg["from"]),
                       cell(leg["to"]), leg["distance"].get<int>(), leg["shortest"].get<int>());
  }
  out << fmt::format("tour     Manhattan {} cells, shortest 4-connected {} cells\n",
                     j["tour_manhattan"].get<long>(), j["tour_shortest"].get<long>());
  if (w.grid.width() <= 100 && w.grid.height() <= 100) {
    Overlay overlay;
    overlay.robot = w.start;
    overlay.deliveries = w.deliveries;
    out << '\n' << render(w.grid, overlay);
  }
}

}  // namespace

void add_run_command(CLI::App& app, Streams io) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate a scenario and report its figures");
  run->add_option("scenario", options->scenario, "Scenario YAML file")->required();
  run->add_flag("--json", options->json, "Print one JSON object instead of the readable summary");
  run->add_option("--seed", options->seed, "Override the scenario's seed");
  run->callback([options, io] {
    Scenario s = load_scenario(options->scenario);
    if (options->seed) s.seed = *options->seed;
    if (s.abstract())
      throw InputError(s.file, 0, 0,
                       "an abstract scenario (legs, no world) cannot be simulated; use 'courier "
                       "plan'");
    const World w = build_world(s);
    const Json summary = world_summary(s, w);
    if (options->json)
      io.out << summary.dump() << '\n';
    else
      print_summary(io.out, summary, w);
  });
}

}  // namespace courier
