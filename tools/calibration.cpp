#include "tools/calibration.hpp"

#include <cmath>
#include <limits>

#include "planners/astar.hpp"
#include "planners/held_karp.hpp"
#include "planners/two_opt.hpp"
#include "sim/grid_environment.hpp"
#include "sim/world_generator.hpp"

namespace courier {

PathCalibration calibrate_path_profile(const PathCalibrationOptions& o) {
  const std::size_t m = o.expansions_per_cell.size();
  PathCalibration c;
  c.expansions_per_cell = o.expansions_per_cell;
  std::vector<double> time(m, 0.0);
  std::vector<int> complete(m, 0);
  double planned_cells = 0, fallback_time = 0, fallback_cells = 0;
  double expansions = 0;
  double ratio_sum = 0, ratio_sq = 0;  // per-leg expansions per cell, for its spread
  const std::size_t step_limit = static_cast<std::size_t>(o.width) * o.height * 64;

  for (std::uint64_t world_index = 0; c.legs < o.legs; ++world_index) {
    const World w = random_world(o.width, o.height, o.density, o.locations_per_world - 1,
                                 o.seed * 1000003 + world_index);
    const GridEnvironment env(w.grid);
    Cell from = w.start;
    for (Cell to : w.deliveries) {
      if (c.legs == o.legs) break;
      const double d = manhattan(from, to);
      c.total_distance += d;
      ++c.legs;
      // One search, resumed budget after budget: the same as separate runs.
      AStar<GridEnvironment> search(env, from, to);
      for (std::size_t j = 0; j < m; ++j) {
        const double target = std::floor(o.expansions_per_cell[j] * d);
        const auto budget = static_cast<std::uint64_t>(std::min(target, 1e15));
        if (budget > search.work_done()) search.step(budget - search.work_done());
        const std::vector<Cell> path = search.best_path();
        const Cell end = path.empty() ? from : path.back();
        const NavigatorRun rest = navigate(w.grid, end, to, o.navigator, step_limit);
        const double prefix = path.empty() ? 0 : static_cast<double>(path.size() - 1);
        time[j] += prefix / o.speed + o.motion.unplanned_time(rest.steps, rest.wall_steps, o.speed);
        if (search.outcome() == Outcome::complete) ++complete[j];
        if (j == 0) {
          fallback_time += o.motion.unplanned_time(rest.steps, rest.wall_steps, o.speed);
          fallback_cells += static_cast<double>(rest.steps);
        }
      }
      search.step(std::numeric_limits<std::uint64_t>::max());
      planned_cells += static_cast<double>(search.best_path().size() - 1);
      const double e = static_cast<double>(search.work_done());
      expansions += e;
      const double ratio = e / std::max(d, 1.0);
      ratio_sum += ratio;
      ratio_sq += ratio * ratio;
      from = to;
    }
  }
  const double total = c.total_distance;
  for (std::size_t j = 0; j < m; ++j) {
    c.travel_per_cell.push_back(time[j] / total);
    c.complete_fraction.push_back(static_cast<double>(complete[j]) / c.legs);
  }
  c.planned_ratio = planned_cells / total;
  c.unplanned_ratio = fallback_time / (total / o.speed);
  c.unplanned_length_ratio = fallback_cells / total;
  c.expansions_ratio = expansions / total;
  const double mean_ratio = ratio_sum / c.legs;
  c.expansions_cv =
      std::sqrt(std::max(0.0, ratio_sq / c.legs - mean_ratio * mean_ratio)) / mean_ratio;
  return c;
}

scheduling::PathProfile convex_profile(const PathCalibration& c, double expansion_cost) {
  std::vector<scheduling::Breakpoint> points;
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    points.push_back({c.expansions_per_cell[j] * expansion_cost, c.travel_per_cell[j]});
  // Lower convex hull (Andrew's monotone chain, lower part), then keep only
  // the strictly falling part.
  std::vector<scheduling::Breakpoint> hull;
  for (const auto& p : points) {
    while (hull.size() >= 2) {
      const auto& a = hull[hull.size() - 2];
      const auto& b = hull.back();
      const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      if (cross <= 0)
        hull.pop_back();
      else
        break;
    }
    hull.push_back(p);
  }
  std::vector<scheduling::Breakpoint> falling{hull.front()};
  for (std::size_t i = 1; i < hull.size(); ++i)
    if (hull[i].y < falling.back().y - 1e-12) falling.push_back(hull[i]);
  return scheduling::PathProfile::piecewise(falling);
}

scheduling::PathProfile paper_profile(const PathCalibration& c, double expansion_cost,
                                      double speed) {
  return scheduling::PathProfile::paper(c.planned_ratio, c.unplanned_ratio,
                                        c.expansions_ratio * expansion_cost, speed);
}

}  // namespace courier

namespace courier {

namespace {

// Least-squares lambda of F(k) = 1 - e^{-lambda k} over the pooled curve,
// by golden-section search (the squared error is unimodal in lambda).
double fit_lambda(const std::vector<double>& fraction) {
  auto error = [&](double lambda) {
    double e = 0;
    for (std::size_t k = 0; k < fraction.size(); ++k) {
      const double r = fraction[k] - (1 - std::exp(-lambda * static_cast<double>(k)));
      e += r * r;
    }
    return e;
  };
  double lo = 1e-4, hi = 5.0;
  for (int it = 0; it < 200; ++it) {
    const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
    if (error(m1) < error(m2))
      hi = m2;
    else
      lo = m1;
  }
  return (lo + hi) / 2;
}

}  // namespace

std::vector<TourCalibrationRow> calibrate_tour_profile(const TourCalibrationOptions& o) {
  std::vector<TourCalibrationRow> rows;
  const double area = static_cast<double>(o.width) * o.height;
  for (int n = o.min_locations; n <= o.max_locations; ++n) {
    double optimal = 0, local = 0, exchanges = 0, possible = 0;
    std::vector<std::vector<double>> curves;  // per trial: length after 0, 1, ... exchanges
    for (int t = 0; t < o.trials; ++t) {
      const World w = random_world(o.width, o.height, o.density, n - 1,
                                   o.seed * 7919 + static_cast<std::uint64_t>(n) * 100003 + t);
      auto city = [&](int i) { return i == 0 ? w.start : w.deliveries[i - 1]; };
      const DistanceMatrix d =
          DistanceMatrix::from(n, [&](int i, int j) { return manhattan(city(i), city(j)); });
      Tour initial(n);
      for (int i = 0; i < n; ++i) initial[i] = i;  // the random draw order is the random tour
      const double best = held_karp(d, TourKind::open).length;
      TwoOpt<DistanceMatrix> search(d, initial, TourKind::open);
      std::vector<double> lengths{search.best_length()};
      for (;;) {
        const std::uint64_t before = search.work_done();
        const Outcome outcome = search.step(1);
        if (search.work_done() > before) lengths.push_back(search.best_length());
        if (outcome == Outcome::complete) break;
      }
      optimal += best;
      local += lengths.back();
      exchanges += static_cast<double>(lengths.size() - 1);
      possible += lengths.front() - best;
      curves.push_back(std::move(lengths));
    }
    // F(k) pooled over trials (ratio of means), a finished trial staying at
    // its local optimum, for k up to twice the mean number of exchanges.
    const auto horizon = static_cast<std::size_t>(2 * exchanges / o.trials) + 2;
    std::vector<double> fraction(horizon, 0.0);
    for (std::size_t k = 0; k < horizon; ++k) {
      double gained = 0;
      for (const auto& c : curves) gained += c.front() - c[std::min(k, c.size() - 1)];
      fraction[k] = possible > 0 ? gained / possible : 0;
    }
    rows.push_back({n, optimal / o.trials / std::sqrt(n * area), fit_lambda(fraction),
                    local / optimal, exchanges / o.trials});
  }
  return rows;
}

}  // namespace courier
