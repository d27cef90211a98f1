// A scenario opened for one run: the one path `run`, `plan`, `step`,
// `compare` (its templates) and Python take from a file to what they plan
// and simulate; the soak (tools/soak/soak.cpp) opens its random scenarios
// by it too.
//
// Its overrides are applied first, so that everything checked after (the
// world, the profile) is the scenario as it will run; its world is built
// once (grid scenarios), `profile: auto` is resolved on that same world
// (auto_profile.hpp), so a map is read and labelled once, and the rest of
// its model is resolved once (tools/runs/resolved_scenario.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/runs/resolved_scenario.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> scheduler;  // a name of the scheduler table
  std::optional<std::string> planner;    // a registered path planner's name
  // `--set KEY=VALUE`, in order: before the file is parsed, the node of its
  // YAML at the dotted KEY (`deliveries`, `world.obstacle_density`) is set
  // to VALUE read as YAML (`0.3`, `[1, 2]`), so the normal parser validates
  // the result. Applies to a scenario opened from a file.
  std::vector<std::string> set;
  // False: a grid world that does not ask for `profile: auto` plans with the
  // built-in profile, rescaled, even where its world lies outside that
  // profile's domain (where it would otherwise be calibrated): the soak's
  // thousands of random worlds. An explicit `profile: auto` is resolved.
  bool calibrate_by_default = true;
};

// From a command's --seed, --scheduler (empty: none) and --set.
inline ScenarioOverrides command_overrides(std::optional<std::uint64_t> seed,
                                           const std::string& scheduler,
                                           std::vector<std::string> set = {}) {
  ScenarioOverrides o;
  o.seed = seed;
  if (!scheduler.empty()) o.scheduler = scheduler;
  o.set = std::move(set);
  return o;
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

// A scenario with its overrides applied, its world built and `profile:
// auto` resolved, its model not yet: compare's templates, each resolved per
// trial and scheduler (ResolvedScenario).
struct OpenedScenario {
  Scenario scenario;
  std::optional<World> world;  // build_world(scenario); none for an abstract scenario
};

// Throws InputError as load_scenario, build_world and resolve_profile do,
// and for an override's unknown scheduler or planner (Kind::usage, named
// "scheduler" or "planner"). `simulation`: for a command that simulates,
// what an abstract scenario is told before anything is resolved
// (require_world, tools/runs/prepared_run.hpp); empty: it may be planned.
// `s` is parsed already: its overrides' `set` must be empty
// (std::invalid_argument otherwise).
OpenedScenario open_template(Scenario s, const ScenarioOverrides& overrides = {},
                             const std::string& simulation = {});
OpenedScenario open_template(const std::string& path, const ScenarioOverrides& overrides = {},
                             const std::string& simulation = {});

// open_template, then its model resolved (throws InputError as
// ResolvedScenario does).
ResolvedScenario open_scenario(Scenario s, const ScenarioOverrides& overrides = {},
                               const std::string& simulation = {});
ResolvedScenario open_scenario(const std::string& path, const ScenarioOverrides& overrides = {},
                               const std::string& simulation = {});

}  // namespace courier
