// Calibration of the performance profiles by Monte Carlo over standard
// worlds, as a batch of independent units (tools/experiments/batch.hpp): the worlds of
// the path-planning calibration, then the random tours of the
// tour-improvement one. Each unit is a pure function of the options and its
// index and returns a text record; the reduction reads the records in index
// order. So a calibration is the same for any thread count, and N shards
// merged are the single-machine run.
//
// Path planning. For each leg (consecutive locations of a random standard
// world) and each budget of e expansions per cell, A* runs floor(e d)
// expansions, the robot follows the planned prefix at speed v and the
// fallback navigator from its end, exactly as the execution does. The
// expected travel per cell is pooled as a ratio of means,
// Y(e) = sum T_i(e) / sum d_i (never a mean of per-leg ratios: per-leg curves
// are S-shaped and heavy-tailed), and the profile is the lower convex hull of
// the points (x = e * expansion_cost, Y(e)). The paper's one-slope form is
// fitted beside it: a = planned path length / d, b = fallback time / (d / v),
// tau_pt = expansions per cell (ratio of means) * expansion_cost.
//
// Tour improvement, on the paper's terms: random locations of standard worlds
// (start + deliveries), Manhattan d_ij, open tours from the start, 2-opt from
// the random initial order. For each number of locations n:
//   kappa(n)   expected optimal length / sqrt(n W H), so the optimum is
//              kappa(n) sqrt(n W H) (Beardwood-Halton-Hammersley scaling);
//              Held-Karp's up to n = 16, beyond it the best of several local
//              searches (a reference, not a proven optimum);
//   limit_kappa(n)  the same for the length 2-opt converges to, its local
//              optimum: the profile's D* when only n and the world are known;
//   limit_tree(n)  2-opt's local optimum over the length of the locations'
//              minimum spanning tree (planners/spanning_tree.hpp): D* given
//              where the locations are, known before any improvement. The paper's g(t) = D* +
//              e^{-lambda t / t0}(D_S - D*) tends to D*; with the true optimum there, g promises
//              the 2-4% that 2-opt never gains (and Sched-2's prediction was 5% short on standard
//              scenarios);
//   lambda(n)  the least-squares fit of F(k) = 1 - e^{-lambda k}, F(k) the
//              pooled improvement after k exchanges as a fraction of all
//              there is to gain, sum(L_0 - L_k) / sum(L_0 - L_local);
//   the 2-opt local optimum's ratio to the optimum and the exchanges it took.
// Every estimate carries a 95% confidence interval over units (estimate.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "sim/grid.hpp"
#include "sim/motion_model.hpp"
#include "sim/navigator.hpp"
#include "tools/experiments/estimate.hpp"
#include "tools/scenario/leg_spread.hpp"
#include "tools/scenario/profile_classes.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace courier {

struct PathCalibrationOptions {
  int width = 64;
  int height = 64;
  double density = 0.2;
  // A fixed map (a Moving AI grid): every world is this grid with its start
  // and deliveries drawn afresh; null: random worlds of width x height.
  std::shared_ptr<const Grid> map;
  int legs = 2400;               // at least 2,000: expansions per cell are heavy-tailed
  int locations_per_world = 13;  // start + 12 deliveries: 12 legs per world
  // Legs in the order 2-opt improves the random tour to (its local optimum,
  // Manhattan, open from the start) rather than the random order: the legs
  // the robot drives after tour improvement (pr2, pr3) are shorter, and the
  // per-cell profile is not quite scale-free.
  bool improved_order = false;
  // What that 2-opt measures the tour in (tools/scenario/tour_distance.hpp):
  // the scenario's tour distance, so that these are the legs it drives.
  TourDistance tour_distance = TourDistance::manhattan;
  std::uint64_t seed = 1;
  double speed = 1.0;
  MotionModel motion;
  NavigatorOptions navigator;
  // The anytime path planner measured, by its registered name
  // (sim/path_planner.hpp): a user's planner gets its own profile.
  std::string planner = "astar";
  // The world's landmark table (sim/landmarks.hpp, world_landmarks), read by
  // a planner that uses one and by the landmark metric: absent, the default.
  std::optional<int> landmarks;
  // Each leg's d is its landmark bound d_L (sim/leg_metric.hpp), so that the
  // profile, the classes and the spread are per d_L cell, as the schedulers
  // judge a map's legs (tools/scenario/scenario_metric.hpp); else Manhattan.
  bool landmark_metric = false;
  // Budgets in expansions per cell of d, increasing; the
  // last should complete nearly every leg (reported: `complete_fraction`).
  std::vector<double> expansions_per_cell{0, 0.25, 0.5, 0.75, 1,  1.5, 2,  2.5, 3,  4, 5,
                                          6, 8,    10,  12,   16, 20,  24, 32,  48, 64};
};

struct PathCalibration {
  std::vector<double> expansions_per_cell;  // the budgets e
  std::vector<Estimate> travel_per_cell;    // pooled Y(e), seconds per cell
  std::vector<double> complete_fraction;    // legs whose path was complete at e
  double total_distance = 0;                // sum of d over legs
  int legs = 0;
  int worlds = 0;
  Estimate planned_ratio;           // a: optimal path length / d (ratio of means)
  Estimate unplanned_ratio;         // b: fallback time / (d / v)
  Estimate unplanned_length_ratio;  // fallback cells / d
  Estimate expansions_ratio;        // full A* expansions / d (ratio of means)
  double expansions_cv = 0;         // CV of per-leg full expansions per cell (the spread)
  // Per leg (in record order): d and travel seconds at each budget, for the
  // spread of leg outcomes (leg_spread()).
  std::vector<double> leg_distance;
  std::vector<double> leg_complete;             // expansions per cell of the complete plan
  std::vector<std::vector<double>> leg_travel;  // [leg][budget]
  double min_distance = 0, max_distance = 0;
};

// The measured spread of single legs around the pooled profile: per class of
// d (tertiles of the measured legs), an evenly spaced sample of up to
// kSpreadLegs legs (by d within the class), each with its complete plan's
// expansions per cell and its travel over the pooled expected travel at every
// budget. What prediction intervals resample (tools/scenario/leg_spread.hpp).
inline constexpr std::size_t kSpreadLegs = 150;
LegSpread leg_spread(const PathCalibration& c);

// The convex profile of each class of d, the spread's tertiles (none when
// there are too few legs for classes): convex_profile of the class's legs.
ProfileClasses class_profiles(const PathCalibration& c, double expansion_cost);

// The batch's path units are its worlds.
std::size_t path_units(const PathCalibrationOptions& options);
std::string measure_path_unit(const PathCalibrationOptions& options, std::size_t world);
PathCalibration reduce_path_units(const PathCalibrationOptions& options,
                                  const std::vector<std::string>& records);
// All units in this thread, then the reduction.
PathCalibration calibrate_path_profile(const PathCalibrationOptions& options);

// The convex profile in seconds: x = e * expansion_cost, lower convex hull,
// strictly falling (flat tails dropped), complete_at = expansions per cell *
// expansion_cost (the mean cost of a complete plan).
scheduling::PathProfile convex_profile(const PathCalibration& c, double expansion_cost);
// The paper's one-slope profile from the same measurements.
scheduling::PathProfile paper_profile(const PathCalibration& c, double expansion_cost,
                                      double speed);

struct TourCalibrationOptions {
  int width = 64;
  int height = 64;
  double density = 0.2;
  std::shared_ptr<const Grid> map;  // as in PathCalibrationOptions
  int trials = 300;
  std::uint64_t seed = 1;
  int min_locations = 4;
  int max_locations = 30;
  // Where every trial draws its locations (tour_cells); filled once before
  // measuring, since a big world's components take a while. When null each
  // unit computes them itself.
  std::shared_ptr<const std::vector<Cell>> cells;
  // What tours are measured in (2-opt, the optimum, the spanning tree): the
  // scenario's tour distance; landmark distance over the world's table of
  // `landmarks` landmarks (absent: the default count).
  TourDistance distance = TourDistance::manhattan;
  std::optional<int> landmarks;
  // The lengths recorded (the curve, the optimum, the spanning tree) are in
  // the legs' metric, as PathCalibrationOptions::landmark_metric: the
  // landmark bound over the same table when set, else Manhattan.
  bool landmark_metric = false;
};

// The cells tour trials draw their locations from: the free cells of the
// largest 4-connected component of the map, or of one random world of the
// options' size and density. One world serves every trial (a huge world is
// built once, not once a trial): in Manhattan distance, which sees no
// obstacles, or in landmark distance over that world's table.
std::vector<Cell> tour_cells(const TourCalibrationOptions& options);

inline constexpr int kExactTourMaxLocations = 16;  // Held-Karp's reach here

struct TourCalibrationRow {
  int locations = 0;
  bool exact = true;     // optimum by Held-Karp; else the best-of-local-searches reference
  Estimate kappa;        // optimal length / sqrt(n W H)
  Estimate limit_kappa;  // 2-opt's local optimum / sqrt(n W H): the profile's D*
  Estimate limit_tree;   // 2-opt's local optimum / the locations' spanning tree
  double lambda = 0;
  Estimate two_opt_ratio;        // local optimum / optimum (ratio of means)
  Estimate exchanges;            // to the local optimum
  std::vector<double> fraction;  // pooled F(k), k = 0, 1, ... (the fitted points)
  // The spread of the conditional model: each trial's local optimum over
  // limit_tree x its spanning tree, at its kResidualQuantiles quantiles
  // (0%, 5%, ..., 100%).
  std::vector<double> tree_residuals;
};
inline constexpr std::size_t kResidualQuantiles = 21;

std::size_t tour_units(const TourCalibrationOptions& options);
std::string measure_tour_unit(const TourCalibrationOptions& options, std::size_t unit);
std::vector<TourCalibrationRow> reduce_tour_units(const TourCalibrationOptions& options,
                                                  const std::vector<std::string>& records);
std::vector<TourCalibrationRow> calibrate_tour_profile(const TourCalibrationOptions& options);

}  // namespace courier
