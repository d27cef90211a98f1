// The tour model conditioned on where the locations are: D* from their
// spanning tree predicts the length 2-opt really reaches on each world far
// better than D* from n and the world's size alone, without bias; Pr-III's
// suffixes get their own trees; a profile file without the ratio (older
// calibrations) falls back to kappa(n) sqrt(n W H).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planners/spanning_tree.hpp"
#include "planners/two_opt.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/scenario.hpp"
#include "tools/scenario/scenario_metric.hpp"

namespace {

using namespace courier;

// A standard world (64 x 64, p = 0.2, 12 deliveries).
std::string standard(const std::string& scheduler, int seed) {
  return "world: {width: 64, height: 64, obstacle_density: 0.2}\ndeliveries: 12\nscheduler: " +
         scheduler + "\nseed: " + std::to_string(seed) + "\n";
}

// 2-opt from the given (random) order to its local optimum: what pr2 drives.
double local_optimum(const World& w) {
  std::vector<Cell> cells{w.start};
  cells.insert(cells.end(), w.deliveries.begin(), w.deliveries.end());
  const int n = static_cast<int>(cells.size());
  const DistanceMatrix d =
      DistanceMatrix::from(n, [&](int i, int j) { return manhattan(cells[i], cells[j]); });
  Tour initial(n);
  for (int i = 0; i < n; ++i) initial[i] = i;
  TwoOpt<DistanceMatrix> search(d, initial, TourKind::open);
  while (search.step(1000) != Outcome::complete) {
  }
  return search.best_length();
}

}  // namespace

TEST_CASE("D* from the locations' spanning tree predicts 2-opt's result per world") {
  double conditional_error = 0, plain_error = 0, conditional_bias = 0, mean_length = 0;
  const int worlds = 150;
  for (int seed = 1; seed <= worlds; ++seed) {
    Scenario s = parse_scenario(standard("pr2", seed), "t.yaml");
    const World w = build_world(s);
    const int n = static_cast<int>(w.deliveries.size()) + 1;
    const double truth = local_optimum(w);
    const auto conditional =
        scenario_tour_profile(*scheduling::find_scheduler(s.scheduler), s, w.deliveries.size(), &w,
                              scenario_leg_metric(s, w.grid));
    REQUIRE(conditional);
    const scheduling::TourProfile plain =
        default_tour_profile(n, w.grid.width(), w.grid.height(), s.exchange_cost);
    conditional_error += std::abs(conditional->optimal_length() - truth);
    conditional_bias += conditional->optimal_length() - truth;
    plain_error += std::abs(plain.optimal_length() - truth);
    mean_length += truth;
  }
  mean_length /= worlds;
  const double conditional_mae = conditional_error / worlds / mean_length;
  const double plain_mae = plain_error / worlds / mean_length;
  MESSAGE("mean |D* - 2-opt| / mean: conditional ", conditional_mae, ", plain ", plain_mae);
  CHECK(conditional_mae < 0.7 * plain_mae);
  CHECK(std::abs(conditional_bias / worlds / mean_length) < 0.03);
}

TEST_CASE("Pr-III's suffixes are priced with their own spanning trees") {
  Scenario s = parse_scenario(standard("pr3", 7), "t.yaml");
  const World w = build_world(s);
  const std::vector<double> trees = tour_spanning_trees(w.start, w.deliveries);
  const std::size_t whole = w.deliveries.size() + 1;
  REQUIRE(trees.size() == whole + 1);
  // The whole tour's tree, computed directly.
  std::vector<Cell> cells{w.start};
  cells.insert(cells.end(), w.deliveries.begin(), w.deliveries.end());
  const DistanceMatrix all = DistanceMatrix::from(
      static_cast<int>(whole), [&](int i, int j) { return manhattan(cells[i], cells[j]); });
  CHECK(trees[whole] == spanning_tree_length(all));
  const auto tour = scenario_tour_profile(*scheduling::find_scheduler(s.scheduler), s,
                                          w.deliveries.size(), &w, scenario_leg_metric(s, w.grid));
  REQUIRE(tour);
  const ProfileFile& file = default_profile_file();
  for (std::size_t n = 4; n <= whole; ++n) {
    double ratio = 0;
    for (const auto& [m, r] : file.tree_ratio)
      if (static_cast<std::size_t>(m) == n) ratio = r;
    REQUIRE(ratio > 0);
    CHECK(tour->optimal_length_for(n, whole) == doctest::Approx(ratio * trees[n]));
  }
  // Nested suffixes: a longer suffix's tree is never shorter.
  for (std::size_t n = 2; n < whole; ++n) CHECK(trees[n] <= trees[n + 1]);
}

TEST_CASE("a profile file without spanning_tree_ratio falls back to kappa(n) sqrt(n W H)") {
  const std::string text =
      "profile: {breakpoints: [[0, 3], [1, 1]]}\n"
      "tour_model:\n  kappa: [[4, 0.7], [10, 0.9]]\n  lambda: [[4, 1.0], [10, 0.5]]\n"
      "calibration:\n  world: {width: 50, height: 20, obstacle_density: 0.1}\n";
  const ProfileFile file = parse_profile_file(text, "old.yaml");
  CHECK(file.tree_ratio.empty());
  const auto tour = file.tour_for(7, 0.2, {0, 0, std::vector<double>(8, 100.0)});
  REQUIRE(tour);
  CHECK(tour->optimal_length() == doctest::Approx(0.8 * std::sqrt(7.0 * 50 * 20)));
  // With the ratio, the tree decides (and the world's size does not matter).
  const std::string with_ratio =
      "profile: {breakpoints: [[0, 3], [1, 1]]}\n"
      "tour_model:\n  kappa: [[4, 0.7], [10, 0.9]]\n  lambda: [[4, 1.0], [10, 0.5]]\n"
      "  spanning_tree_ratio: [[4, 1.1], [10, 1.2]]\n"
      "calibration:\n  world: {width: 50, height: 20, obstacle_density: 0.1}\n";
  const ProfileFile conditional = parse_profile_file(with_ratio, "new.yaml");
  const auto given = conditional.tour_for(7, 0.2, {0, 0, std::vector<double>(8, 100.0)});
  REQUIRE(given);
  CHECK(given->optimal_length() == doctest::Approx(1.15 * 100.0));
  const auto unknown = conditional.tour_for(7, 0.2);
  REQUIRE(unknown);
  CHECK(unknown->optimal_length() == doctest::Approx(0.8 * std::sqrt(7.0 * 50 * 20)));
}

TEST_CASE("the tour model's residuals cover 2-opt's result around D* as often as they say") {
  // The built-in calibration's quantiles of (2-opt's local optimum) / D*
  // for 13 locations, against 2-opt on worlds it never saw.
  const std::vector<double> q = default_profile_file().tour_residuals(13);
  REQUIRE(q.size() == 21);
  int inside = 0;
  const int worlds = 200;
  for (int seed = 1001; seed < 1001 + worlds; ++seed) {
    Scenario s = parse_scenario(standard("pr2", seed), "t.yaml");
    const World w = build_world(s);
    const auto tour =
        scenario_tour_profile(*scheduling::find_scheduler(s.scheduler), s, w.deliveries.size(), &w,
                              scenario_leg_metric(s, w.grid));
    REQUIRE(tour);
    const double r = local_optimum(w) / tour->optimal_length();
    inside += q[1] <= r && r <= q[19] ? 1 : 0;  // its 5% and 95% quantiles
  }
  const double coverage = static_cast<double>(inside) / worlds;
  MESSAGE("2-opt within the residuals' central 90%: ", coverage);
  CHECK(coverage > 0.84);
  CHECK(coverage < 0.96);
}

TEST_CASE("profile files read the residual quantiles, and refuse unordered ones naming the line") {
  const std::string head =
      "profile: {breakpoints: [[0, 3], [1, 1]]}\n"
      "tour_model:\n  kappa: [[4, 0.7], [10, 0.9]]\n  lambda: [[4, 1.0], [10, 0.5]]\n"
      "  spanning_tree_ratio: [[4, 1.1], [10, 1.2]]\n";
  const ProfileFile file =
      parse_profile_file(head + "  spanning_tree_residuals: [[4, 0.9, 1.0, 1.2]]\n", "p.yaml");
  CHECK(file.tour_residuals(4) == std::vector<double>{0.9, 1.0, 1.2});
  CHECK(file.tour_residuals(5).empty());
  std::string error;
  try {
    parse_profile_file(head + "  spanning_tree_residuals:\n    - [4, 0.9, 1.2, 1.0]\n", "p.yaml");
  } catch (const InputError& e) {
    error = e.what();
  }
  CHECK(error.find("p.yaml:7") != std::string::npos);
  CHECK(error.find("increasing") != std::string::npos);
}

TEST_CASE("pr2's up-front 90% interval covers about 90% of simulated standard worlds") {
  // It resamples the tour model's residual and unequal legs; with equal legs
  // of the predicted tour alone it covered under 80% here.
  int covered = 0;
  const int worlds = 200;
  for (int seed = 1; seed <= worlds; ++seed) {
    const auto run = prepare_run(parse_scenario(standard("pr2", seed), "t.yaml"));
    REQUIRE(run->interval);
    run->execution->run();
    const double simulated = run->execution->simulated_completion();
    covered += (*run->interval)[0] <= simulated && simulated <= (*run->interval)[1] ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / worlds;
  MESSAGE("pr2's interval covers ", coverage);
  CHECK(coverage > 0.82);
  CHECK(coverage < 0.96);
}
