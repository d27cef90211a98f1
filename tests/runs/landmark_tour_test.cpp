// Tours in landmark distance (`tour: {distance: landmark}`,
// tools/scenario/tour_distance.hpp; sim/improved_tour.hpp): 2-opt's result
// is a 2-opt local optimum under the landmark bound, checked by brute force
// over a bound recomputed from the table's columns; on a map built so that
// Manhattan pairs cells a wall keeps apart, it differs from the Manhattan
// tour and is shorter along the map; a run drives exactly that tour,
// deterministically; the key's parsing and errors; the calibration of the
// tour model searches in it and measures in the legs' distance.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "planners/spanning_tree.hpp"
#include "sim/bfs.hpp"
#include "sim/improved_tour.hpp"
#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "sim/map_file.hpp"
#include "tools/experiments/batch.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/experiments/profile_calibration.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/scenario.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace {

using namespace courier;
namespace fs = std::filesystem;

constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

fs::path data(const std::string& name) { return fs::path(COURIER_DATA_DIR) / "movingai" / name; }

// 15 x 12: a wall down column 7 from the top to row 10, open only in the
// bottom row, so the two top corners either side of it are 2 cells apart by
// Manhattan and 24 moves apart on the map.
Grid walled_map() {
  std::string text = "type octile\nheight 12\nwidth 15\nmap\n";
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 15; ++x) text += x == 7 && y <= 10 ? '@' : '.';
    text += '\n';
  }
  return parse_map(text, "walled.map");
}

// The landmark bound recomputed from the table's columns (Landmarks::distance),
// not through lower_bound.
int bound(const Landmarks& table, Cell a, Cell b) {
  int best = manhattan(a, b);
  for (int i = 0; i < table.count(); ++i) {
    const int da = table.distance(i, a), db = table.distance(i, b);
    if (da >= 0 && db >= 0) best = std::max(best, std::abs(da - db));
  }
  return best;
}

template <class Distance>
long long open_length(Cell origin, const std::vector<Cell>& order, Distance d) {
  long long sum = 0;
  Cell from = origin;
  for (const Cell c : order) {
    sum += d(from, c);
    from = c;
  }
  return sum;
}

// No 2-opt move shortens the open tour: every reversal of order[i..j],
// j = the end included (the open tour's tail move), brute force.
template <class Distance>
bool two_opt_local_optimum(Cell origin, const std::vector<Cell>& order, Distance d) {
  const long long length = open_length(origin, order, d);
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      std::vector<Cell> moved = order;
      std::reverse(moved.begin() + static_cast<long>(i), moved.begin() + static_cast<long>(j) + 1);
      if (open_length(origin, moved, d) < length) return false;
    }
  return true;
}

const Cell kStart{0, 0};
// Given so that 2-opt from this order keeps the top corners together in
// Manhattan distance.
const std::vector<Cell> kDeliveries{{6, 0}, {0, 10}, {8, 0}, {14, 10}, {14, 0}};

}  // namespace

TEST_CASE("landmark 2-opt: a local optimum under the landmark bound, not Manhattan's tour") {
  const Grid grid = walled_map();
  const auto table = shared_landmarks(grid, 16);
  const LegMetric landmark(table);
  REQUIRE(landmark.uses_landmarks());
  const ImprovedTour by_landmark = improved_tour(kStart, kDeliveries, landmark, kAll);
  const ImprovedTour by_manhattan = improved_tour(kStart, kDeliveries, LegMetric{}, kAll);
  REQUIRE(by_landmark.local_optimum);
  REQUIRE(by_manhattan.local_optimum);
  CHECK(
      std::is_permutation(by_landmark.order.begin(), by_landmark.order.end(), kDeliveries.begin()));
  const auto landmark_d = [&](Cell a, Cell b) { return bound(*table, a, b); };
  CHECK(two_opt_local_optimum(kStart, by_landmark.order, landmark_d));
  CHECK(two_opt_local_optimum(kStart, by_manhattan.order, manhattan));
  // Built to differ: Manhattan's optimum is not landmark distance's, and
  // the landmark tour is the shorter one along the map (BFS).
  CHECK(by_landmark.order != by_manhattan.order);
  CHECK(!two_opt_local_optimum(kStart, by_manhattan.order, landmark_d));
  const auto true_d = [&](Cell a, Cell b) { return bfs_distance(grid, a, b); };
  CHECK(open_length(kStart, by_landmark.order, true_d) <
        open_length(kStart, by_manhattan.order, true_d));
  // Deterministic, and interrupted 2-opt is a prefix of the same run.
  CHECK(improved_tour(kStart, kDeliveries, landmark, kAll).order == by_landmark.order);
  const ImprovedTour one = improved_tour(kStart, kDeliveries, landmark, 1);
  CHECK(one.exchanges == 1);
  CHECK(!one.local_optimum);
  // The spanning trees the tour model conditions on, in the same metric.
  const std::vector<double> trees = tour_spanning_trees(kStart, kDeliveries, landmark);
  std::vector<Cell> all{kStart};
  all.insert(all.end(), kDeliveries.begin(), kDeliveries.end());
  CHECK(trees.back() == spanning_tree_length(tour_distances(all, landmark)));
  CHECK(trees.back() > tour_spanning_trees(kStart, kDeliveries).back());
}

namespace {

std::string maze_pr2(const std::string& tour) {
  return "world: {map: " + data("maze/maze512-32-9.map").string() +
         "}\nseed: 3\ndeliveries: 10\nscheduler: pr2\nplanning: {expansion_cost: 0.01}\n"
         "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n"
         "tour_profile: {optimal_length: 10, lambda: 0.3, exchange_time: 0.05}\n" +
         tour;
}

std::unique_ptr<PreparedRun> run_of(const std::string& text) {
  auto run = prepare_run(parse_scenario(text, "s.yaml"));
  run->execution->run();
  REQUIRE(run->execution->violations().empty());
  return run;
}

}  // namespace

TEST_CASE("a pr2 run on the maze drives the landmark tour, deterministically") {
  const auto landmark = run_of(maze_pr2("tour: {distance: landmark}\n"));
  const auto manhattan_run = run_of(maze_pr2("tour: {distance: manhattan}\n"));
  const auto defaulted = run_of(maze_pr2(""));
  const World& w = landmark->world;
  const Execution& e = *landmark->execution;
  REQUIRE(e.tour_exchanges() > 0);
  // The run's tour is 2-opt's in landmark distance over the world's table,
  // after as many exchanges as it made.
  const LegMetric metric(world_landmarks(w.grid, std::nullopt));
  CHECK(e.tour() == improved_tour(w.start, w.deliveries, metric, e.tour_exchanges()).order);
  const Execution& m = *manhattan_run->execution;
  CHECK(m.tour() == improved_tour(w.start, w.deliveries, LegMetric{}, m.tour_exchanges()).order);
  CHECK(e.tour() != m.tour());
  // Shorter along the maze, and the default on a map is the landmark tour
  // (Manhattan with landmarks off).
  const auto true_d = [&](Cell a, Cell b) { return bfs_distance(w.grid, a, b); };
  CHECK(open_length(w.start, e.tour(), true_d) < open_length(w.start, m.tour(), true_d));
  CHECK(defaulted->execution->tour() == e.tour());
  const std::string off = "planning: {expansion_cost: 0.01, landmarks: 0}";
  std::string text = maze_pr2("");
  text.replace(text.find("planning: {expansion_cost: 0.01}"), 32, off);
  CHECK(run_of(text)->execution->tour() == m.tour());
  // The same scenario and seed: the same run.
  const auto again = run_of(maze_pr2("tour: {distance: landmark}\n"));
  CHECK(again->execution->tour() == e.tour());
  CHECK(again->execution->simulated_completion() == e.simulated_completion());
  REQUIRE(again->execution->legs().size() == e.legs().size());
  for (std::size_t i = 0; i < e.legs().size(); ++i) {
    CHECK(again->execution->legs()[i].end == e.legs()[i].end);
    CHECK(again->execution->legs()[i].expansions == e.legs()[i].expansions);
  }
}

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kWorld = "world: {width: 16, height: 16}\ndeliveries: 4\n";

}  // namespace

TEST_CASE("tour.distance: read, defaulted, and its errors name the line") {
  CHECK(!parse_scenario(kWorld, "s.yaml").tour_distance);
  CHECK(tour_distance_of(parse_scenario(kWorld, "s.yaml")) == TourDistance::manhattan);
  const std::string maze = "world: {map: " + data("maze/maze512-32-9.map").string() + "}\n";
  CHECK(tour_distance_of(parse_scenario(maze + "deliveries: 4\n", "s.yaml")) ==
        TourDistance::landmark);
  CHECK(tour_distance_of(parse_scenario(maze + "deliveries: 4\nplanning: {landmarks: 0}\n",
                                        "s.yaml")) == TourDistance::manhattan);
  CHECK(tour_distance_of(parse_scenario(maze + "deliveries: 4\ntour: {distance: manhattan}\n",
                                        "s.yaml")) == TourDistance::manhattan);
  CHECK(tour_distance_of(parse_scenario(kWorld + "tour: {distance: landmark}\n", "s.yaml")) ==
        TourDistance::landmark);
  CHECK(tour_distance_of(parse_scenario(kWorld + "tour: {distance: manhattan}\n", "s.yaml")) ==
        TourDistance::manhattan);
  CHECK(!parse_scenario(kWorld + "tour: {}\n", "s.yaml").tour_distance);

  const std::string unknown = error_of(kWorld + "tour: {distance: euclid}\n");
  CHECK(unknown.find("s.yaml:3:") != std::string::npos);
  CHECK(unknown.find("unknown tour distance 'euclid' (expected manhattan or landmark)") !=
        std::string::npos);
  CHECK(error_of(kWorld + "tour: {metric: landmark}\n").find("s.yaml:3:") != std::string::npos);
  CHECK(error_of(kWorld + "tour: landmark\n").find("s.yaml:3:") != std::string::npos);
  CHECK(error_of(kWorld + "tour: {distance: [landmark]}\n").find("s.yaml:3:") != std::string::npos);
  const std::string no_table =
      error_of(kWorld + "planning: {landmarks: 0}\ntour: {distance: landmark}\n");
  CHECK(no_table.find("s.yaml:4:") != std::string::npos);
  CHECK(no_table.find("planning.landmarks is 0") != std::string::npos);
  CHECK(error_of("legs: [3, 4]\ntour: {distance: landmark}\n").find("s.yaml:2:") !=
        std::string::npos);
}

TEST_CASE("tour calibration: 2-opt in the tour distance, lengths in the legs' distance") {
  Scenario s = parse_scenario("world: {map: " + data("maze/maze512-32-9.map").string() +
                                  "}\ndeliveries: 12\ntour: {distance: landmark}\n",
                              "s.yaml");
  const CalibrationSetup landmark = scenario_calibration_setup(s, 300, 2);
  s.tour_distance = TourDistance::manhattan;
  const CalibrationSetup plain = scenario_calibration_setup(s, 300, 2);
  CHECK(landmark.tour.distance == TourDistance::landmark);
  CHECK(landmark.path.tour_distance == TourDistance::landmark);
  // Landmark tours are calibrated apart; Manhattan ones keep their keys.
  CHECK(calibration_fingerprint(landmark) == calibration_fingerprint(plain) + " tours=landmark");
  // A tour unit searches in its tour distance and records in the legs'
  // (on a map, d_L whatever the tour distance): the same draw, optimum and
  // tree as the Manhattan unit, the same random tour, and a local optimum
  // that is shorter in d_L in all (the Manhattan unit minimised another).
  TourCalibrationOptions o = landmark.tour;
  o.min_locations = o.max_locations = 12;
  o.trials = 6;
  TourCalibrationOptions m = o;
  m.distance = TourDistance::manhattan;
  double landmark_final = 0, manhattan_final = 0;
  int differ = 0;
  for (std::size_t u = 0; u < tour_units(o); ++u) {
    const std::vector<double> a = parse_numbers(measure_tour_unit(o, u));
    const std::vector<double> b = parse_numbers(measure_tour_unit(m, u));
    REQUIRE(a.size() >= 4);
    REQUIRE(b.size() >= 4);
    CHECK(a[0] == b[0]);  // n, optimum, spanning tree, lengths after 0, 1, ... exchanges
    CHECK(a[1] == b[1]);
    CHECK(a[2] == b[2]);
    CHECK(a[3] == b[3]);
    CHECK(b.back() >= b[1]);  // no 2-opt beats the optimum in its own distance
    differ += a.back() != b.back() ? 1 : 0;
    landmark_final += a.back();
    manhattan_final += b.back();
  }
  CHECK(differ > 0);
  CHECK(landmark_final < manhattan_final);
}
