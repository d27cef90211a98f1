// A scenario opened for a run (tools/experiments/opened_scenario.hpp): the
// overrides come first, so the world built and checked is the one that runs,
// and what run, plan and step then use is that one world.
#include "tools/experiments/opened_scenario.hpp"

#include <doctest/doctest.h>

#include "sim/input_error.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"

namespace courier {
namespace {

const char* const kStandard =
    "world: {width: 64, height: 64, obstacle_density: 0.2}\ndeliveries: 12\nseed: 3\n";

bool same_world(const World& a, const World& b) {
  return a.grid == b.grid && a.start == b.start && a.deliveries == b.deliveries;
}

}  // namespace

TEST_CASE("overrides are applied before the world is built") {
  const OpenedScenario opened =
      open_scenario(parse_scenario(kStandard, "s.yaml"), {.seed = 7, .scheduler = "pr2"});
  CHECK(opened.scenario.seed == 7);
  CHECK(opened.scenario.scheduler == "pr2");
  REQUIRE(opened.world);
  CHECK(same_world(*opened.world, build_world(opened.scenario)));
  Scenario other = parse_scenario(kStandard, "s.yaml");
  CHECK_FALSE(same_world(*opened.world, build_world(other)));  // seed 3's world differs
}

TEST_CASE("run and plan read the opened world: the same legs as building it afresh") {
  ScenarioOverrides seed_11;
  seed_11.seed = 11;
  const OpenedScenario opened = open_scenario(parse_scenario(kStandard, "s.yaml"), seed_11);
  const scheduling::Schedule planned = plan_scenario(opened.scenario, opened.world_or_null());
  const scheduling::Schedule fresh = plan_scenario(opened.scenario);
  CHECK(schedule_distances(planned) == schedule_distances(fresh));
  const auto run = prepare_run(opened.scenario, opened.world_or_null());
  CHECK(same_world(run->world, *opened.world));
  CHECK(schedule_distances(run->scheduled) == schedule_distances(planned));
}

TEST_CASE("an abstract scenario opens without a world") {
  const OpenedScenario opened = open_scenario(
      parse_scenario("legs: [10, 20]\nprofile: {a: 1, b: 3, tau_pt: 0.5}\n", "a.yaml"));
  CHECK_FALSE(opened.world);
  CHECK(opened.world_or_null() == nullptr);
  CHECK(plan_scenario(opened.scenario).legs.size() == 2);
}

TEST_CASE("a bad override is the scenario's error, found when it opens") {
  // Too many deliveries for the world: the error names the scenario.
  CHECK_THROWS_AS(
      open_scenario(parse_scenario(
          "world: {width: 4, height: 4, obstacle_density: 0}\ndeliveries: 40\n", "tiny.yaml")),
      InputError);
}

}  // namespace courier
