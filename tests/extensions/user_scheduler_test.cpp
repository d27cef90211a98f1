// The worked example of a user's scheduler (tools/examples/user_scheduler):
// once registered, `steepest` is usable from plan, run and compare like the
// built-in ones, from scenario files and from the options.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../cli/cli_support.hpp"
#include "../scratch_dir.hpp"
#include "tools/examples/register_examples.hpp"
#include "tools/examples/user_scheduler.hpp"
#include "tools/io/json.hpp"

namespace courier {
namespace {

using testing::run_courier;

struct Registered {
  Registered() { examples::register_examples(); }
} registered;

std::filesystem::path write(const std::string& name, const std::string& text) {
  static const testing::ScratchDir dir("courier_user_scheduler_test");
  return dir.write(name, text);
}

// A convex profile whose first segment ends at x_1 = 0.5 s per cell.
const char* kProfile = "profile: {breakpoints: [[0, 3.0], [0.5, 2.0], [2.0, 1.0]]}\n";

TEST_CASE("plan: the scenario's scheduler `steepest` gives every leg d * x_1") {
  const auto file = write("user_scheduler_abstract.yaml",
                          std::string("scheduler: steepest\nlegs: [10, 4, 7]\n") + kProfile);
  const auto r = run_courier({"plan", file.string(), "--json"});
  REQUIRE(r.status == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["scheduler"] == "steepest");
  CHECK(j["legs"][0]["deliberation"] == 5.0);
  CHECK(j["legs"][1]["deliberation"] == 2.0);
  CHECK(j["legs"][2]["deliberation"] == 3.5);
  // Sched-1 on the same legs differs: the example is a straw man, not pr1.
  const auto pr1 = write("user_scheduler_pr1.yaml",
                         std::string("scheduler: pr1\nlegs: [10, 4, 7]\n") + kProfile);
  const Json p = Json::parse(run_courier({"plan", pr1.string(), "--json"}).out);
  CHECK(p["predicted_completion"].get<double>() < j["predicted_completion"].get<double>());
}

TEST_CASE("run --scheduler steepest simulates it; unknown names list it") {
  const std::string corridor = COURIER_SOURCE_DIR "/scenarios/examples/corridor.yaml";
  const auto r = run_courier({"run", corridor, "--scheduler", "steepest", "--json"});
  REQUIRE(r.status == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["scheduler"] == "steepest");
  CHECK(j["simulation"]["violations"].empty());
  CHECK(j["simulated_completion"].get<double>() > 0);
  const auto bad = run_courier({"run", corridor, "--scheduler", "steepes"});
  CHECK(bad.status == 2);
  CHECK(bad.err.find("steepest") != std::string::npos);
}

TEST_CASE("compare puts steepest beside pr1, paired against the baselines") {
  const auto r = run_courier({"compare", "--trials", "4", "--schedulers", "none,pr1,steepest",
                              "--threads", "2", "--no-progress"});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\nsteepest ") != std::string::npos);
  CHECK(r.out.find("steepest vs none") != std::string::npos);
  CHECK(r.out.find("pr1 vs none") != std::string::npos);
  // :paper works for it too (the paper's one-slope fit of the same calibration).
  const auto paper = run_courier(
      {"compare", "--trials", "2", "--schedulers", "steepest,steepest:paper", "--no-progress"});
  REQUIRE(paper.status == 0);
  CHECK(paper.out.find("steepest vs steepest:paper") != std::string::npos);
}

}  // namespace
}  // namespace courier
