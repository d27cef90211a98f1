// A scenario opened for a run (tools/experiments/opened_scenario.hpp): the
// overrides come first, so the world built and checked is the one that runs,
// and what run, plan and step then use is that one world.
#include "tools/experiments/opened_scenario.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "../scratch_dir.hpp"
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
  const ResolvedScenario opened =
      open_scenario(parse_scenario(kStandard, "s.yaml"), command_overrides(7, "pr2"));
  CHECK(opened.scenario().seed == 7);
  CHECK(opened.scenario().scheduler == "pr2");
  CHECK(opened.traits().id == scheduling::SchedulerId::pr2);
  REQUIRE(opened.world());
  CHECK(same_world(*opened.world(), build_world(opened.scenario())));
  Scenario other = parse_scenario(kStandard, "s.yaml");
  CHECK_FALSE(same_world(*opened.world(), build_world(other)));  // seed 3's world differs
}

TEST_CASE("an override's unknown scheduler or planner is a usage error naming it") {
  ScenarioOverrides scheduler, planner;
  scheduler.scheduler = "pr9";
  planner.planner = "dijkstra-ish";
  for (const ScenarioOverrides& bad : {scheduler, planner}) {
    try {
      open_scenario(parse_scenario(kStandard, "s.yaml"), bad);
      FAIL("expected an InputError");
    } catch (const InputError& e) {
      CHECK(e.kind() == InputError::Kind::usage);
      CHECK(e.file() == (bad.scheduler ? "scheduler" : "planner"));
    }
  }
}

TEST_CASE("a command that simulates refuses an abstract scenario before resolving it") {
  // No profile: resolving would fail; the refusal comes first.
  const Scenario abstract = parse_scenario("legs: [10, 20]\n", "a.yaml");
  try {
    open_scenario(abstract, {}, "use 'courier plan'");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("cannot be simulated; use 'courier plan'") !=
          std::string::npos);
  }
}

TEST_CASE("run and plan read the opened world: the same legs as building it afresh") {
  ScenarioOverrides seed_11;
  seed_11.seed = 11;
  const ResolvedScenario opened = open_scenario(parse_scenario(kStandard, "s.yaml"), seed_11);
  const scheduling::Schedule planned = plan_scenario(opened);
  const scheduling::Schedule fresh = plan_scenario(ResolvedScenario(opened.scenario()));
  CHECK(schedule_distances(planned) == schedule_distances(fresh));
  const auto run = prepare_run(opened);
  CHECK(same_world(run->world, *opened.world()));
  CHECK(schedule_distances(run->scheduled) == schedule_distances(planned));
}

TEST_CASE("an abstract scenario opens without a world") {
  const ResolvedScenario opened = open_scenario(
      parse_scenario("legs: [10, 20]\nprofile: {a: 1, b: 3, tau_pt: 0.5}\n", "a.yaml"));
  CHECK(opened.world() == nullptr);
  CHECK(opened.legs() == std::vector<double>{10, 20});
  CHECK(plan_scenario(opened).legs.size() == 2);
}

TEST_CASE("a bad override is the scenario's error, found when it opens") {
  // Too many deliveries for the world: the error names the scenario.
  CHECK_THROWS_AS(
      open_scenario(parse_scenario(
          "world: {width: 4, height: 4, obstacle_density: 0}\ndeliveries: 40\n", "tiny.yaml")),
      InputError);
}

// The message of the InputError `f` throws, and its kind.
template <typename F>
std::pair<std::string, InputError::Kind> error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.what(), e.kind()};
  }
  return {"", InputError::Kind::value};
}

ScenarioOverrides setting(std::vector<std::string> set) {
  ScenarioOverrides o;
  o.set = std::move(set);
  return o;
}

TEST_CASE("--set reaches top-level and nested keys, and the parsed scenario shows them") {
  const testing::ScratchDir dir("courier_set_test");
  const std::string file = dir.write("s.yaml", kStandard).string();
  const Scenario s = load_scenario(
      file, {"deliveries=25", "world.obstacle_density=0.3", "robot.start=[1, 2]", "seed=9"});
  CHECK(s.delivery_count == 25);
  REQUIRE(s.world);
  CHECK(s.world->obstacle_density == 0.3);
  CHECK(s.world->width == 64);  // the rest as in the file
  REQUIRE(s.start);
  CHECK(s.start->cell == Cell{1, 2});
  CHECK(s.seed == 9);
  CHECK(s.name == "s");  // named for the file, as without --set
  // Later settings win; a mapping made on the way.
  CHECK(load_scenario(file, {"deliveries=5", "deliveries=6"}).delivery_count == 6);
  CHECK(load_scenario(file, {"planning.expansion_cost=0.9"}).expansion_cost == 0.9);
  // The opened scenario is the one set: its world has 25 deliveries.
  const ResolvedScenario opened = open_scenario(file, setting({"deliveries=25"}));
  REQUIRE(opened.world());
  CHECK(opened.world()->deliveries.size() == 25);
  // A setting mends a file that lacks a key.
  const std::string partial =
      dir.write("p.yaml", "world: {width: 16, height: 16, obstacle_density: 0}\n").string();
  CHECK(load_scenario(partial, {"deliveries=3"}).delivery_count == 3);
}

TEST_CASE("a --set the format does not know, or a malformed one, is an error naming it") {
  const testing::ScratchDir dir("courier_set_test");
  const std::string file = dir.write("s.yaml", kStandard).string();
  const auto unknown = error_of([&] { load_scenario(file, {"world.widht=8"}); });
  CHECK(unknown.first.rfind("--set: world.widht=8: ", 0) == 0);
  CHECK(unknown.first.find("unknown key 'widht'") != std::string::npos);
  const auto top = error_of([&] { load_scenario(file, {"deliveries=5", "speed=2"}); });
  CHECK(top.first.rfind("--set: speed=2: ", 0) == 0);  // the setting it is due to
  const auto refused = error_of([&] { load_scenario(file, {"world.obstacle_density=1.5"}); });
  CHECK(refused.first.rfind("--set: world.obstacle_density=1.5: ", 0) == 0);
  for (const char* bad :
       {"deliveries", "=3", "world..width=3", "deliveries=[1,", "deliveries=", "seed.x=3"}) {
    CAPTURE(bad);
    const auto e = error_of([&] { load_scenario(file, {bad}); });
    CHECK(e.first.rfind(std::string("--set: ") + bad + ": ", 0) == 0);
    CHECK(e.second == InputError::Kind::usage);
  }
  CHECK(error_of([&] {
          load_scenario(file, {"deliveries=many"});
        }).first.rfind("--set: deliveries=many: deliveries: ", 0) == 0);
  // The file's own error keeps its line, whatever is set.
  const std::string broken =
      dir.write("b.yaml", "seed: 1\nworld: {width: x, height: 4}\ndeliveries: 2\n").string();
  CHECK(error_of([&] { load_scenario(broken, {"deliveries=3"}); }).first.rfind(broken + ":2:", 0) ==
        0);
  // Settings apply to a file; a scenario parsed already cannot take them.
  CHECK_THROWS_AS(open_scenario(parse_scenario(kStandard, "s.yaml"), setting({"seed=2"})),
                  std::invalid_argument);
}

TEST_CASE("a --set scenario's cells keep the file's lines for messages") {
  const testing::ScratchDir dir("courier_set_test");
  const std::string file = dir.write("c.yaml",
                                     "seed: 1\nworld: {width: 8, height: 8, obstacle_density: 0}\n"
                                     "deliveries:\n  - [1, 1]\n  - [2, 2]\n")
                               .string();
  const Scenario plain = load_scenario(file);
  const Scenario set = load_scenario(file, {"seed=4"});
  REQUIRE(set.delivery_cells.size() == 2);
  CHECK(set.delivery_cells[1].line == plain.delivery_cells[1].line);
  CHECK(set.deliveries_line == plain.deliveries_line);
  CHECK(load_scenario(file, {"deliveries=[[3, 3]]"}).delivery_cells[0].line == 0);
}

}  // namespace courier
