// A scenario opened for one run: the one path `run`, `plan`, `step` and
// `compare` take from a file to what they plan and simulate.
//
// Its command-line overrides are applied first, so that everything checked
// after (the world, the profile) is the scenario as it will run; its world
// is built once (grid scenarios), and `profile: auto` is resolved on that
// same world (auto_profile.hpp), so a map is read and labelled once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/world.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> scheduler;  // a name of the scheduler table
  // `--set KEY=VALUE`, in order: before the file is parsed, the node of its
  // YAML at the dotted KEY (`deliveries`, `world.obstacle_density`) is set
  // to VALUE read as YAML (`0.3`, `[1, 2]`), so the normal parser validates
  // the result. Applies to a scenario opened from a file.
  std::vector<std::string> set;
};

// From a command's --seed, --scheduler (empty: none) and --set.
inline ScenarioOverrides command_overrides(std::optional<std::uint64_t> seed,
                                           const std::string& scheduler,
                                           std::vector<std::string> set = {}) {
  return {seed, scheduler.empty() ? std::nullopt : std::optional<std::string>(scheduler),
          std::move(set)};
}

// The scenario file with `set` applied (ScenarioOverrides::set), parsed as
// load_scenario parses it. A problem of the file itself is reported at its
// line; one the settings cause (a key the format does not know, a value it
// refuses) as an InputError naming the --set; a malformed setting (no '=',
// an empty key, a VALUE that is not YAML, a KEY through a non-mapping) is a
// usage error. With `inputs`, lists the files read, as load_scenario(path,
// inputs) does.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& set,
                       std::vector<ScenarioInput>* inputs = nullptr);

struct OpenedScenario {
  Scenario scenario;           // overrides applied, profile resolved
  std::optional<World> world;  // build_world(scenario); none for an abstract scenario
  const World* world_or_null() const { return world ? &*world : nullptr; }
};

// Throws InputError as load_scenario, build_world and resolve_profile do.
// `s` is parsed already: its overrides' `set` must be empty
// (std::invalid_argument otherwise).
OpenedScenario open_scenario(Scenario s, const ScenarioOverrides& overrides = {});
OpenedScenario open_scenario(const std::string& path, const ScenarioOverrides& overrides = {});

}  // namespace courier
