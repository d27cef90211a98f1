// A user's profile given to the schedulers (tools/examples/user_profile,
// scheduling/sampled_profile): from a function, sampled and made convex;
// from a file; and used by make_schedule and by a scenario's plan.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "scheduling/sampled_profile.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "tools/examples/user_profile.hpp"
#include "tools/runs/planning.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {
namespace {

using scheduling::PathProfile;

TEST_CASE("a convex function's samples are its breakpoints") {
  const PathProfile p = examples::exponential_profile(1.0, 3.0, 0.4);
  const auto& points = p.breakpoints();
  REQUIRE(points.size() == 25);
  for (const auto& b : points) CHECK(b.y == doctest::Approx(1.0 + 2.0 * std::exp(-b.x / 0.4)));
  CHECK(p.per_cell_travel(0) == doctest::Approx(3.0));
  CHECK(p.travel_time(10, 0) == doctest::Approx(30.0));
}

TEST_CASE("a non-convex function becomes the lower convex hull of its samples, cut where flat") {
  // S-shaped: slow start, fast middle, then flat: the hull skips the slow start.
  auto s_curve = [](double x) { return x < 1 ? 3.0 - 0.2 * x : x < 2 ? 2.8 - 1.5 * (x - 1) : 1.3; };
  const std::vector<double> x{0, 0.5, 1, 1.5, 2, 3, 4};
  const PathProfile p = scheduling::sampled_profile(s_curve, x, 0.8);
  for (double t : x) CHECK(p.per_cell_travel(t) <= s_curve(t) + 1e-12);  // never above
  CHECK(p.breakpoints().back().x == 2);                                  // the flat tail is dropped
  CHECK(p.breakpoints().size() == 2);  // (0, 3) straight to (2, 1.3)
  CHECK(p.complete_at() == 0.8);
  CHECK_THROWS_AS(scheduling::sampled_profile(s_curve, std::vector<double>{0.5, 1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(scheduling::sampled_profile([](double) { return -1.0; }, x),
                  std::invalid_argument);
}

TEST_CASE("the schedulers take a user's profile: make_schedule and a scenario's plan") {
  const PathProfile p = examples::exponential_profile(1.0, 3.0, 0.4);
  const std::vector<double> legs{10, 4, 7};
  const auto s = scheduling::make_schedule("pr1", p, legs, std::nullopt);
  CHECK(s.predicted_completion ==
        doctest::Approx(scheduling::sched1(p, legs).predicted_completion));
  CHECK(s.predicted_completion < p.travel_time(21, 0));  // planning pays on this profile

  Scenario abstract;
  abstract.file = "(test)";
  abstract.legs = legs;
  abstract.profile = p;
  CHECK(plan_scenario(ResolvedScenario(abstract)).predicted_completion == s.predicted_completion);

  // From a file: the calibrated default, as a profile file.
  const PathProfile standard =
      examples::profile_from_file(COURIER_SOURCE_DIR "/scenarios/profiles/standard.yaml");
  abstract.profile = standard;
  CHECK(plan_scenario(ResolvedScenario(abstract)).predicted_completion ==
        scheduling::sched1(standard, legs).predicted_completion);
}

}  // namespace
}  // namespace courier
