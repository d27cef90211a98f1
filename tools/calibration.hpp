// Calibration of the path-planning profile by Monte Carlo over standard
// worlds: how long a leg takes, on average, after a given amount of A*.
//
// For each leg (consecutive locations of random standard worlds) and each
// budget of e expansions per cell, A* runs floor(e d) expansions, the robot
// follows the planned prefix at speed v and the fallback navigator from its
// end, exactly as the execution does. The expected travel per cell is pooled
// over legs as a ratio of means, Y(e) = sum T_i(e) / sum d_i (never a mean of
// per-leg ratios: per-leg curves are S-shaped and heavy-tailed), and the
// profile is the lower convex hull of the points (x = e * expansion_cost,
// Y(e)). The paper's one-slope form is fitted beside it: a = planned path
// length / d, b = fallback time / (d / v), tau_pt = mean expansions per cell
// (ratio of means) * expansion_cost.
#pragma once

#include <cstdint>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "sim/motion_model.hpp"
#include "sim/navigator.hpp"

namespace courier {

struct PathCalibrationOptions {
  int width = 64;
  int height = 64;
  double density = 0.2;
  int legs = 2400;               // at least 2,000: expansions per cell are heavy-tailed
  int locations_per_world = 13;  // start + 12 deliveries: 12 legs per world
  std::uint64_t seed = 1;
  double speed = 1.0;
  MotionModel motion;
  NavigatorOptions navigator;
  // Budgets in expansions per cell of Manhattan distance, increasing; the
  // last should complete nearly every leg (reported: `complete_fraction`).
  std::vector<double> expansions_per_cell{0, 0.25, 0.5, 0.75, 1,  1.5, 2,  2.5, 3,  4, 5,
                                          6, 8,    10,  12,   16, 20,  24, 32,  48, 64};
};

struct PathCalibration {
  std::vector<double> expansions_per_cell;  // the budgets e
  std::vector<double> travel_per_cell;      // pooled Y(e), seconds per cell
  std::vector<double> complete_fraction;    // legs whose path was complete at e
  double total_distance = 0;                // sum of d over legs
  int legs = 0;
  double planned_ratio = 0;           // a: optimal path length / d (ratio of means)
  double unplanned_ratio = 0;         // b: fallback time / (d / v)
  double unplanned_length_ratio = 0;  // fallback cells / d
  double expansions_ratio = 0;        // full A* expansions / d (ratio of means)
  double expansions_cv = 0;           // CV of per-leg full expansions per cell
};

PathCalibration calibrate_path_profile(const PathCalibrationOptions& options);

// The convex profile in seconds: x = e * expansion_cost, lower convex hull,
// strictly falling (flat tails dropped).
scheduling::PathProfile convex_profile(const PathCalibration& c, double expansion_cost);
// The paper's one-slope profile from the same measurements.
scheduling::PathProfile paper_profile(const PathCalibration& c, double expansion_cost,
                                      double speed);

}  // namespace courier

namespace courier {

// Calibration of the tour-improvement profile, on the paper's terms: random
// locations of standard worlds (start + deliveries), Manhattan d_ij, open
// tours from the start, 2-opt from the random initial order. For each number
// of locations n it measures
//   kappa(n)   the expected optimal (Held-Karp) length / sqrt(n W H), so that
//              D*(n) = kappa(n) sqrt(n W H) (Beardwood-Halton-Hammersley scaling);
//   lambda(n)  the least-squares fit of F(k) = 1 - e^{-lambda k}, F(k) the
//              pooled improvement after k exchanges as a fraction of the
//              largest possible, sum(L_0 - L_k) / sum(L_0 - D*);
//   the 2-opt local optimum's ratio to the optimum and the exchanges it took.
struct TourCalibrationOptions {
  int width = 64;
  int height = 64;
  double density = 0.2;
  int trials = 300;
  std::uint64_t seed = 1;
  int min_locations = 4;
  int max_locations = 16;  // Held-Karp's reach
};

struct TourCalibrationRow {
  int locations = 0;
  double kappa = 0;
  double lambda = 0;
  double two_opt_ratio = 0;  // mean local optimum / optimum
  double exchanges = 0;      // mean exchanges to the local optimum
};

std::vector<TourCalibrationRow> calibrate_tour_profile(const TourCalibrationOptions& options);

}  // namespace courier
