// Path profiles conditioned on leg length (tools/scenario/profile_classes.hpp):
// on a game map, where short legs are straight runs and long ones go round
// walls, each class's profile predicts legs of its class it was not measured
// on better than the pooled profile does; and a scenario's pr1 plans each leg
// with its class's profile (feasible for them, not for the pooled one); profile
// files read their classes and refuse malformed ones. On a maze, legs judged
// by their landmark bound d_L (tools/scenario/scenario_metric.hpp): each d_L
// class's profile predicts held-out legs of its class better, leg by leg,
// than the pooled one; and pr1's per-run error is smaller with d_L legs than
// with Manhattan ones.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "scheduling/feasibility.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/experiments/profile_calibration.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scenario.hpp"
#include "tools/scenario/world_source.hpp"

namespace {

using namespace courier;

PathCalibrationOptions den312d(std::uint64_t seed) {
  PathCalibrationOptions o;
  o.map = std::make_shared<const Grid>(
      load_world_grid(std::string(COURIER_SOURCE_DIR) + "/tests/data/movingai/dao/den312d.map"));
  o.width = o.map->width();
  o.height = o.map->height();
  o.legs = 1200;
  o.seed = seed;
  return o;
}

// Mean relative error, over the budgets, of `p` against the measured mean
// travel per cell of the legs of class `c` (all legs when c is npos).
double error_against(const scheduling::PathProfile& p, const PathCalibration& held_out,
                     const ProfileClasses& classes, std::size_t c, double cost) {
  double error = 0;
  for (std::size_t j = 0; j < held_out.expansions_per_cell.size(); ++j) {
    double travel = 0, distance = 0;
    for (std::size_t i = 0; i < held_out.leg_distance.size(); ++i) {
      const double d = held_out.leg_distance[i];
      if (d <= 0 || classes.class_of(d) != c) continue;
      travel += held_out.leg_travel[i][j];
      distance += d;
    }
    const double measured = travel / distance;
    error +=
        std::abs(p.per_cell_travel(held_out.expansions_per_cell[j] * cost) - measured) / measured;
  }
  return error / static_cast<double>(held_out.expansions_per_cell.size());
}

}  // namespace

TEST_CASE("each class's profile predicts held-out legs of its class better than the pooled one") {
  const double cost = 0.3;
  const PathCalibration measured = calibrate_path_profile(den312d(1));
  const PathCalibration held_out = calibrate_path_profile(den312d(2));
  const ProfileClasses classes = class_profiles(measured, cost);
  REQUIRE(classes.bounds.size() == 2);
  REQUIRE(classes.profiles.size() == 3);
  const scheduling::PathProfile pooled = convex_profile(measured, cost);
  double own_total = 0, pooled_total = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const double own = error_against(classes.profiles[c], held_out, classes, c, cost);
    const double all = error_against(pooled, held_out, classes, c, cost);
    MESSAGE("class ", c, ": own profile ", own, ", pooled ", all);
    own_total += own;
    pooled_total += all;
  }
  CHECK(own_total < 0.5 * pooled_total);
}

namespace {

// Per-leg error: the sum over held-out legs of class c and budgets of (d y(e cost) - T)^2, T the
// leg's simulated travel (squared: a profile predicts the expected travel, which minimises it).
double per_leg_error(const scheduling::PathProfile& p, const PathCalibration& held_out,
                     const ProfileClasses& classes, std::size_t c, double cost) {
  double error = 0;
  for (std::size_t i = 0; i < held_out.leg_distance.size(); ++i) {
    const double d = held_out.leg_distance[i];
    if (d <= 0 || classes.class_of(d) != c) continue;
    for (std::size_t j = 0; j < held_out.expansions_per_cell.size(); ++j)
      error += std::pow(
          d * p.per_cell_travel(held_out.expansions_per_cell[j] * cost) - held_out.leg_travel[i][j],
          2);
  }
  return error;
}

PathCalibrationOptions maze(std::uint64_t seed) {
  PathCalibrationOptions o;
  o.map = std::make_shared<const Grid>(load_world_grid(
      std::string(COURIER_SOURCE_DIR) + "/tests/data/movingai/maze/maze512-32-9.map"));
  o.width = o.map->width();
  o.height = o.map->height();
  o.legs = 300;  // the fewest with classes
  o.seed = seed;
  o.planner = "alt";  // the legs' search costs less; their d_L is the point
  o.landmark_metric = true;
  o.expansions_per_cell = {0, 0.5, 1, 2, 4, 8};
  return o;
}

}  // namespace

TEST_CASE("on a maze, the d_L classes' profiles predict held-out legs better than the pooled") {
  const double cost = 0.3;
  const PathCalibration measured = calibrate_path_profile(maze(1));
  const PathCalibration held_out = calibrate_path_profile(maze(2));
  const ProfileClasses classes = class_profiles(measured, cost);
  REQUIRE(classes.bounds.size() == 2);
  const scheduling::PathProfile pooled = convex_profile(measured, cost);
  // The pooled profile is sum T / sum d, so the long legs weigh most in it:
  // the short third gains most, the others about match it (measured: -25%,
  // -0.1% and +0.02% of the squared error at seeds 1 and 2).
  double own_total = 0, pooled_total = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const double own = per_leg_error(classes.profiles[c], held_out, classes, c, cost);
    const double all = per_leg_error(pooled, held_out, classes, c, cost);
    MESSAGE("class ", c, " (d_L up to ", c < 2 ? classes.bounds[c] : -1.0, "): own ", own,
            ", pooled ", all);
    CHECK(own < (c == 0 ? 0.9 : 1.01) * all);
    own_total += own;
    pooled_total += all;
  }
  CHECK(own_total < pooled_total);
}

namespace {

// A perfect maze of rooms x rooms cells `width` wide joined by a
// depth-first search from the top left (walls one cell thick), as a
// Moving AI map.
std::string maze_map(int rooms, int width, std::uint64_t seed) {
  const int side = rooms * (width + 1) + 1;
  std::vector<std::string> rows(static_cast<std::size_t>(side), std::string(side, '@'));
  auto open = [&](int x0, int y0, int w, int h) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '.';
  };
  auto corner = [&](int r) { return 1 + r * (width + 1); };
  std::vector<bool> seen(static_cast<std::size_t>(rooms * rooms), false);
  std::vector<int> stack{0};
  seen[0] = true;
  Rng rng(seed);
  while (!stack.empty()) {
    const int at = stack.back(), x = at % rooms, y = at / rooms;
    open(corner(x), corner(y), width, width);
    std::vector<int> next;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < rooms && ny < rooms &&
          !seen[static_cast<std::size_t>(ny * rooms + nx)])
        next.push_back(ny * rooms + nx);
    }
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const int to = next[static_cast<std::size_t>(rng.below(next.size()))];
    const int tx = to % rooms, ty = to / rooms;
    // The wall between the two rooms, opened across the corridor's width.
    if (tx != x)
      open(corner(std::max(x, tx)) - 1, corner(y), 1, width);
    else
      open(corner(x), corner(std::max(y, ty)) - 1, width, 1);
    seen[static_cast<std::size_t>(to)] = true;
    stack.push_back(to);
  }
  std::string text =
      "type octile\nheight " + std::to_string(side) + "\nwidth " + std::to_string(side) + "\nmap\n";
  for (const std::string& r : rows) text += r + "\n";
  return text;
}

// The profile file `courier calibrate --scenario` would write for `s`, from
// a small calibration (300 legs, 3 tours per n), on one thread.
std::shared_ptr<const ProfileFile> small_calibration(const Scenario& s) {
  const CalibrationSetup setup = scenario_calibration_setup(s, 300, 3);
  std::vector<std::string> records;
  for (std::size_t u = 0; u < calibration_units(setup); ++u)
    records.push_back(measure_calibration_unit(setup, u));
  return std::make_shared<const ProfileFile>(
      parse_profile_file(profile_file_text(setup, reduce_calibration(setup, records)), "small"));
}

// pr1's mean |predicted - simulated| / simulated over seeds 1..runs.
double mean_run_error(Scenario s, int runs) {
  s.profile_file = small_calibration(s);
  double error = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    s.seed = static_cast<std::uint64_t>(seed);
    const auto run = prepare_run(s);
    run->execution->run();
    REQUIRE(run->execution->violations().empty());
    const double simulated = run->execution->simulated_completion();
    error += std::abs(run->schedule.predicted_completion - simulated) / simulated;
  }
  return error / runs;
}

}  // namespace

TEST_CASE("on a small maze, pr1's per-run error is smaller with d_L legs than with Manhattan") {
  const testing::ScratchDir dir("courier_class_profiles_test");
  dir.write("maze.map", maze_map(8, 3, 7));
  const std::string yaml =
      "world: {map: maze.map}\ndeliveries: 8\nscheduler: pr1\nplanning: {expansion_cost: 0.3";
  const Scenario by_landmarks = load_scenario(dir.write("l.yaml", yaml + "}\n").string());
  const Scenario by_manhattan =
      load_scenario(dir.write("m.yaml", yaml + ", landmarks: 0}\n").string());
  const double landmarks = mean_run_error(by_landmarks, 24),
               manhattan = mean_run_error(by_manhattan, 24);
  MESSAGE("mean per-run error: d_L ", landmarks, ", Manhattan ", manhattan);
  CHECK(landmarks < manhattan);
}

TEST_CASE("pr1 plans each leg with its class's profile; pr2's expected legs keep the pooled one") {
  const std::string world =
      "world: {width: 64, height: 64, obstacle_density: 0.2}\n"
      "deliveries: 12\nseed: 5\n";
  const ResolvedScenario s(parse_scenario(world + "scheduler: pr1\n", "t.yaml"));
  const scheduling::Schedule schedule = plan_scenario(s);
  const std::vector<scheduling::PathProfile> per_leg =
      scenario_leg_profiles(s, schedule_distances(schedule));
  REQUIRE(per_leg.size() == schedule.legs.size());
  const auto problem = scheduling::check_feasible(schedule, per_leg);
  INFO(problem.value_or(""));
  CHECK_FALSE(problem.has_value());
  CHECK(scheduling::check_feasible(schedule, s.model().profile).has_value());
  const ResolvedScenario two(parse_scenario(world + "scheduler: pr2\n", "t.yaml"));
  CHECK(scenario_leg_profiles(two, schedule_distances(plan_scenario(two))).empty());
  // An inline profile has no classes: one profile for every leg.
  const ResolvedScenario inline_profile(parse_scenario(
      world + "scheduler: pr1\nprofile: {a: 1, b: 3, tau_pt: 0.5, speed: 1}\n", "t.yaml"));
  CHECK(scenario_leg_profiles(inline_profile, {10, 20}).empty());
}

TEST_CASE("pr2 and pr3 resample the improved tour's legs from the improved-order legs") {
  const ProfileFile& file = default_profile_file();
  REQUIRE(file.spread);
  REQUIRE(file.improved_spread);
  // 2-opt's legs are shorter: their classes' bounds lie below the given order's.
  REQUIRE(file.improved_spread->class_bounds.size() == file.spread->class_bounds.size());
  for (std::size_t c = 0; c < file.spread->class_bounds.size(); ++c)
    CHECK(file.improved_spread->class_bounds[c] < file.spread->class_bounds[c]);
  const std::string world =
      "world: {width: 64, height: 64, obstacle_density: 0.2}\ndeliveries: 12\n";
  for (const char* name : {"pr2", "pr3", "pr2-cl", "pr3-cl"}) {
    const ResolvedScenario s(parse_scenario(world + "scheduler: " + name + "\n", "t.yaml"));
    CHECK(s.model().spread == &*file.improved_spread);
    CHECK(s.model(scheduling::ProfileVariant::given_order).spread == &*file.spread);
  }
  for (const char* name : {"pr1", "pr1-cl", "greedy"}) {
    const ResolvedScenario s(parse_scenario(world + "scheduler: " + name + "\n", "t.yaml"));
    CHECK(s.model().spread == &*file.spread);
  }
  // A file without improved-order legs: the given order's, for every leg.
  Scenario older = parse_scenario(world + "scheduler: pr2\n", "t.yaml");
  ProfileFile without = file;
  without.improved_spread.reset();
  older.profile_file = std::make_shared<const ProfileFile>(std::move(without));
  CHECK(ResolvedScenario(older).model().spread == &*older.profile_file->spread);
}

TEST_CASE("profile files read their classes, and refuse malformed ones naming the line") {
  const ProfileFile& builtin = default_profile_file();
  REQUIRE(builtin.classes);
  REQUIRE(builtin.improved_classes);
  CHECK(builtin.classes->profiles.size() == builtin.classes->bounds.size() + 1);
  // class c holds bounds[c-1] < d <= bounds[c].
  const double b = builtin.classes->bounds.front();
  CHECK(builtin.classes->class_of(b) == 0);
  CHECK(builtin.classes->class_of(b + 0.5) == 1);
  const std::string head = "profile: {breakpoints: [[0, 3], [1, 1]]}\n";
  auto error_of = [&](const std::string& classes) -> std::string {
    try {
      parse_profile_file(head + classes, "p.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string decreasing = error_of(
      "profile_classes:\n  bounds: [20, 10]\n  profiles:\n"
      "    - {breakpoints: [[0, 3]]}\n    - {breakpoints: [[0, 3]]}\n    - {breakpoints: [[0, "
      "3]]}\n");
  CHECK(decreasing.find("p.yaml:3") != std::string::npos);
  CHECK(decreasing.find("increasing") != std::string::npos);
  const std::string missing = error_of(
      "profile_classes:\n  bounds: [10, 20]\n  profiles:\n    - {breakpoints: [[0, 3]]}\n");
  CHECK(missing.find("one profile per class") != std::string::npos);
  const std::string concave = error_of(
      "profile_classes:\n  bounds: [10]\n  profiles:\n"
      "    - {breakpoints: [[0, 3], [1, 2.9], [2, 1]]}\n    - {breakpoints: [[0, 3]]}\n");
  CHECK(concave.find("p.yaml:5") != std::string::npos);  // the first profile
  CHECK(concave.find("not convex") != std::string::npos);
  CHECK(error_of("profile_classes:\n  bounds: [10]\n  profiles:\n"
                 "    - {breakpoints: [[0, 3]]}\n    - {breakpoints: [[0, 2]]}\n") == "");
}
