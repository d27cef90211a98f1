// A scenario opened for one run: the one path `run`, `plan` and `step` take
// from a file to what they plan and simulate.
//
// Its command-line overrides are applied first, so that everything checked
// after (the world, the profile) is the scenario as it will run; its world
// is built once (grid scenarios), and `profile: auto` is resolved on that
// same world (auto_profile.hpp), so a map is read and labelled once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sim/world.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> scheduler;  // a name of the scheduler table
};

// From a command's --seed and --scheduler (empty: none).
inline ScenarioOverrides command_overrides(std::optional<std::uint64_t> seed,
                                           const std::string& scheduler) {
  return {seed, scheduler.empty() ? std::nullopt : std::optional<std::string>(scheduler)};
}

struct OpenedScenario {
  Scenario scenario;           // overrides applied, profile resolved
  std::optional<World> world;  // build_world(scenario); none for an abstract scenario
  const World* world_or_null() const { return world ? &*world : nullptr; }
};

// Throws InputError as load_scenario, build_world and resolve_profile do.
OpenedScenario open_scenario(Scenario s, const ScenarioOverrides& overrides = {});
OpenedScenario open_scenario(const std::string& path, const ScenarioOverrides& overrides = {});

}  // namespace courier
