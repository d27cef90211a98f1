// courier world SCENARIO.yaml --out FILE.map: the grid a scenario's seed
// generates (or loads), exported as a Moving AI .map file, so it can be
// opened in other tools and given back to `courier path` or a scenario's
// `world: {map: FILE}`. The start and the deliveries, which a .map cannot
// hold, are printed.
#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <ostream>

#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/text_file.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {
namespace {

struct WorldOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
};

void run_world(const WorldOptions& o, Streams io) {
  check_output_path(o.out, "--out");
  Scenario s = load_scenario(o.scenario);
  if (o.seed) s.seed = *o.seed;
  if (s.abstract())
    throw InputError(o.scenario, 0, 0,
                     "an abstract scenario (legs, no world) has no world to export");
  const World w = build_world(s);
  save_map(w.grid, o.out);
  const std::size_t blocked = w.grid.size() - w.grid.free_count();
  io.out << fmt::format("wrote {}: {} x {}, {} blocked cells ('@'), scenario {} (seed {})\n", o.out,
                        w.grid.width(), w.grid.height(), blocked, s.name, s.seed);
  io.out << fmt::format("start {},{}\ndeliveries (initial order):", w.start.x, w.start.y);
  for (const Cell c : w.deliveries) io.out << fmt::format(" {},{}", c.x, c.y);
  io.out << '\n';
}

}  // namespace

void add_world_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<WorldOptions>();
  CLI::App* cmd = app.add_subcommand(
      "world",
      "Export a grid scenario's world (generated from its seed, or loaded) as a Moving "
      "AI .map file; print its start and deliveries");
  cmd->add_option("scenario", o->scenario, "Grid scenario YAML file")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--out", o->out, "Write the .map here ('.' free, '@' blocked; atomically)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--seed", o->seed, "Override the scenario's seed")->type_name("N");
  cmd->callback([o, io] { run_world(*o, io); });
}

}  // namespace courier
