// A scenario resolves to the same value whichever command opens it: `run`,
// `plan` and `compare` (trial 0 of its --seed, under each scheduler) print
// what they resolved with the hidden --resolved (describe,
// tools/runs/resolved_scenario.hpp), and the three agree, overrides
// included. Python's module is held to the same in tests/python.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "cli_support.hpp"

namespace courier {
namespace {

using testing::run_courier;

const std::string kDefault = COURIER_SOURCE_DIR "/scenarios/default.yaml";
const std::string kTourImprovement = COURIER_SOURCE_DIR "/scenarios/examples/tour-improvement.yaml";

std::string resolved(std::vector<std::string> args) {
  args.push_back("--resolved");
  const testing::Result r = run_courier(args);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return r.out;
}

}  // namespace

TEST_CASE("run, plan and compare resolve a scenario alike") {
  for (const std::string& file : {kDefault, kTourImprovement})
    for (const char* scheduler : {"pr1", "pr2", "pr3", "pr1-cl", "pr2-cl", "pr1-dp", "greedy"})
      for (const char* seed : {"1", "7"}) {
        CAPTURE(file);
        CAPTURE(scheduler);
        CAPTURE(seed);
        const std::string run = resolved({"run", file, "--seed", seed, "--scheduler", scheduler});
        CHECK(run.rfind(std::string("scheduler: ") + scheduler + " (id ", 0) == 0);
        CHECK(resolved({"plan", file, "--seed", seed, "--scheduler", scheduler}) == run);
        CHECK(resolved({"compare", file, "--trials", "1", "--seed", seed, "--schedulers", scheduler,
                        "--no-progress"}) == run);
      }
}

TEST_CASE("compare resolves each of its schedulers as run does, --set and costs included") {
  const std::string pr1 = resolved({"run", kDefault, "--seed", "4", "--set", "deliveries=6",
                                    "--set", "planning.expansion_cost=0.9"});
  const std::string pr2 = resolved({"run", kDefault, "--seed", "4", "--scheduler", "pr2", "--set",
                                    "deliveries=6", "--set", "planning.expansion_cost=0.9"});
  CHECK(pr1 != pr2);
  CHECK(resolved({"compare", kDefault, "--trials", "3", "--seed", "4", "--schedulers", "pr1,pr2",
                  "--set", "deliveries=6", "--expansion-cost", "0.9", "--no-progress"}) ==
        pr1 + pr2);
}

TEST_CASE("what is resolved shows: the world by its seed, the improved order only where used") {
  const std::string one = resolved({"run", kDefault, "--seed", "1"});
  const std::string two = resolved({"run", kDefault, "--seed", "2"});
  auto line = [](const std::string& text, const std::string& head) {
    const std::size_t at = text.find("\n" + head);
    REQUIRE(at != std::string::npos);
    return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  };
  CHECK(line(one, "world:") != line(two, "world:"));
  CHECK(line(one, "  profile:") == line(two, "  profile:"));
  CHECK(one.find("improved order: not resolved") != std::string::npos);
  const std::string pr2 = resolved({"run", kDefault, "--seed", "1", "--scheduler", "pr2"});
  CHECK(pr2.find("improved order:\n  profile:") != std::string::npos);
  CHECK(line(pr2, "tour:") != "tour: none");
  // An abstract scenario: plan resolves it, run refuses it before resolving.
  const std::string abstract = COURIER_SOURCE_DIR "/scenarios/examples/abstract.yaml";
  CHECK(resolved({"plan", abstract}).find("world: none (abstract)") != std::string::npos);
  const testing::Result refused = run_courier({"run", abstract, "--resolved"});
  CHECK(refused.status != 0);
}

}  // namespace courier
