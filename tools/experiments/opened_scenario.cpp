#include "tools/experiments/opened_scenario.hpp"

#include <utility>

#include "tools/experiments/auto_profile.hpp"

namespace courier {

OpenedScenario open_scenario(Scenario s, const ScenarioOverrides& overrides) {
  if (overrides.seed) s.seed = *overrides.seed;
  if (overrides.scheduler) s.scheduler = *overrides.scheduler;
  OpenedScenario opened;
  if (!s.abstract()) opened.world = build_world(s);
  resolve_profile(s, opened.world_or_null());
  opened.scenario = std::move(s);
  return opened;
}

OpenedScenario open_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  return open_scenario(load_scenario(path), overrides);
}

}  // namespace courier
