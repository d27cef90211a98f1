#include "tools/experiments/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planners/held_karp.hpp"
#include "planners/or_opt.hpp"
#include "planners/spanning_tree.hpp"
#include "planners/two_opt.hpp"
#include "scheduling/lower_hull.hpp"
#include "sim/grid_environment.hpp"
#include "sim/improved_tour.hpp"
#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "sim/leg_metric.hpp"
#include "sim/path_planner.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"
#include "tools/experiments/batch.hpp"
#include "tools/scenario/quantile.hpp"

namespace courier {
namespace {

int legs_per_world(const PathCalibrationOptions& o) { return o.locations_per_world - 1; }

// Per-world sums, in record order, then per leg: d and the travel at each
// budget (for the spread of single legs).
struct PathSums {
  double legs = 0, distance = 0, planned = 0, fallback_time = 0, fallback_cells = 0;
  double expansions = 0, ratio_sum = 0, ratio_sq = 0;
  std::vector<double> time, complete;
  std::vector<double> leg_distance, leg_complete;
  std::vector<std::vector<double>> leg_time;  // [leg][budget]
  static constexpr std::size_t fixed = 8;

  std::vector<double> values() const {
    std::vector<double> v{legs,           distance,   planned,   fallback_time,
                          fallback_cells, expansions, ratio_sum, ratio_sq};
    v.insert(v.end(), time.begin(), time.end());
    v.insert(v.end(), complete.begin(), complete.end());
    for (std::size_t i = 0; i < leg_distance.size(); ++i) {
      v.push_back(leg_distance[i]);
      v.push_back(leg_complete[i]);
      v.insert(v.end(), leg_time[i].begin(), leg_time[i].end());
    }
    return v;
  }
  static PathSums from(const std::vector<double>& v, std::size_t budgets) {
    if (v.size() < fixed + 2 * budgets) throw std::invalid_argument("path record of wrong size");
    PathSums s;
    s.legs = v[0], s.distance = v[1], s.planned = v[2], s.fallback_time = v[3];
    s.fallback_cells = v[4], s.expansions = v[5], s.ratio_sum = v[6], s.ratio_sq = v[7];
    const auto at = [&](std::size_t i) { return v.begin() + static_cast<long>(i); };
    s.time.assign(at(fixed), at(fixed + budgets));
    s.complete.assign(at(fixed + budgets), at(fixed + 2 * budgets));
    const auto legs = static_cast<std::size_t>(s.legs);
    if (v.size() != fixed + 2 * budgets + legs * (2 + budgets))
      throw std::invalid_argument("path record of wrong size");
    for (std::size_t i = 0; i < legs; ++i) {
      const std::size_t base = fixed + 2 * budgets + i * (2 + budgets);
      s.leg_distance.push_back(v[base]);
      s.leg_complete.push_back(v[base + 1]);
      s.leg_time.emplace_back(at(base + 2), at(base + 2 + budgets));
    }
    return s;
  }
};

// World `index` of a calibration: the map with fresh locations, or a random
// world of the given size and density.
World calibration_world(const std::shared_ptr<const Grid>& map, int width, int height,
                        double density, int deliveries, std::uint64_t seed) {
  if (!map) return random_world(width, height, density, deliveries, seed);
  Rng rng(seed);
  return place_locations(*map, deliveries, rng);
}

// The deliveries in the order of 2-opt's local optimum from the random
// order, in the metric the execution's 2-opt uses.
std::vector<Cell> two_opt_order(Cell start, const std::vector<Cell>& deliveries,
                                const LegMetric& metric) {
  return improved_tour(start, deliveries, metric, std::numeric_limits<std::uint64_t>::max()).order;
}

}  // namespace

std::size_t path_units(const PathCalibrationOptions& o) {
  const auto per = static_cast<std::size_t>(legs_per_world(o));
  return (static_cast<std::size_t>(o.legs) + per - 1) / per;
}

std::string measure_path_unit(const PathCalibrationOptions& o, std::size_t world_index) {
  const std::size_t m = o.expansions_per_cell.size();
  const int per = legs_per_world(o);
  const int legs = std::min(per, o.legs - static_cast<int>(world_index) * per);
  PathSums s;
  s.time.assign(m, 0.0);
  s.complete.assign(m, 0.0);
  const std::size_t step_limit = static_cast<std::size_t>(o.width) * o.height * 64;
  World w =
      calibration_world(o.map, o.width, o.height, o.density, per, o.seed * 1000003 + world_index);
  if (o.improved_order)
    w.deliveries =
        two_opt_order(w.start, w.deliveries, tour_metric(o.tour_distance, w.grid, o.landmarks));
  const NamedPathPlanner* planner = find_path_planner(o.planner);
  if (planner == nullptr)
    throw InputError(
        "--planner", 0, 0,
        "unknown path planner '" + o.planner + "' (expected one of: " + path_planner_list() + ")",
        InputError::Kind::usage);
  GridEnvironment env(w.grid);
  // One table for the metric and the planner (a map's: built once, shared).
  const std::shared_ptr<const Landmarks> table =
      o.landmark_metric || planner->landmarks ? world_landmarks(w.grid, o.landmarks) : nullptr;
  if (planner->landmarks) env.attach_landmarks(table);
  const LegMetric metric = o.landmark_metric ? LegMetric(table) : LegMetric();
  Cell from = w.start;
  for (int leg = 0; leg < legs; ++leg) {
    const Cell to = w.deliveries[static_cast<std::size_t>(leg)];
    const double d = metric(from, to);
    s.distance += d;
    s.legs += 1;
    s.leg_distance.push_back(d);
    s.leg_time.emplace_back(m, 0.0);
    // One search, resumed budget after budget: the same as separate runs.
    const std::unique_ptr<PathSearch> planned = planner->make(env, from, to);
    PathSearch& search = *planned;
    for (std::size_t j = 0; j < m; ++j) {
      const double target = std::floor(o.expansions_per_cell[j] * d);
      const auto budget = static_cast<std::uint64_t>(std::min(target, 1e15));
      if (budget > search.work_done()) search.step(budget - search.work_done());
      const std::vector<Cell> path = search.best_path();
      const Cell end = path.empty() ? from : path.back();
      const NavigatorRun rest = navigate(w.grid, end, to, o.navigator, step_limit);
      const double prefix = path.empty() ? 0 : static_cast<double>(path.size() - 1);
      const double unplanned = o.motion.unplanned_time(rest.steps, rest.wall_steps, o.speed);
      s.time[j] += prefix / o.speed + unplanned;
      s.leg_time.back()[j] = prefix / o.speed + unplanned;
      if (search.outcome() == Outcome::complete) s.complete[j] += 1;
      if (j == 0) {
        s.fallback_time += unplanned;
        s.fallback_cells += static_cast<double>(rest.steps);
      }
    }
    search.step(std::numeric_limits<std::uint64_t>::max());
    s.planned += static_cast<double>(search.best_path().size() - 1);
    const double e = static_cast<double>(search.work_done());
    s.expansions += e;
    const double ratio = e / std::max(d, 1.0);
    s.leg_complete.push_back(ratio);
    s.ratio_sum += ratio;
    s.ratio_sq += ratio * ratio;
    from = to;
  }
  return format_numbers(s.values());
}

PathCalibration reduce_path_units(const PathCalibrationOptions& o,
                                  const std::vector<std::string>& records) {
  const std::size_t m = o.expansions_per_cell.size();
  std::vector<PathSums> units;
  for (const auto& r : records) units.push_back(PathSums::from(parse_numbers(r), m));
  auto column = [&](auto field) {
    std::vector<double> v;
    for (const auto& u : units) v.push_back(field(u));
    return v;
  };
  const std::vector<double> distance = column([](const PathSums& u) { return u.distance; });
  const std::vector<double> time_scaled =
      column([&](const PathSums& u) { return u.distance / o.speed; });
  PathCalibration c;
  c.expansions_per_cell = o.expansions_per_cell;
  c.worlds = static_cast<int>(units.size());
  double legs = 0, ratio_sum = 0, ratio_sq = 0;
  for (const auto& u : units) {
    c.total_distance += u.distance;
    legs += u.legs;
    ratio_sum += u.ratio_sum;
    ratio_sq += u.ratio_sq;
  }
  c.legs = static_cast<int>(legs);
  for (std::size_t j = 0; j < m; ++j) {
    c.travel_per_cell.push_back(
        ratio_of_means(column([j](const PathSums& u) { return u.time[j]; }), distance));
    double complete = 0;
    for (const auto& u : units) complete += u.complete[j];
    c.complete_fraction.push_back(complete / legs);
  }
  c.planned_ratio = ratio_of_means(column([](const PathSums& u) { return u.planned; }), distance);
  c.unplanned_ratio =
      ratio_of_means(column([](const PathSums& u) { return u.fallback_time; }), time_scaled);
  c.unplanned_length_ratio =
      ratio_of_means(column([](const PathSums& u) { return u.fallback_cells; }), distance);
  c.expansions_ratio =
      ratio_of_means(column([](const PathSums& u) { return u.expansions; }), distance);
  const double mean_ratio = ratio_sum / legs;
  c.expansions_cv =
      std::sqrt(std::max(0.0, ratio_sq / legs - mean_ratio * mean_ratio)) / mean_ratio;
  for (const auto& u : units) {
    c.leg_distance.insert(c.leg_distance.end(), u.leg_distance.begin(), u.leg_distance.end());
    c.leg_complete.insert(c.leg_complete.end(), u.leg_complete.begin(), u.leg_complete.end());
    c.leg_travel.insert(c.leg_travel.end(), u.leg_time.begin(), u.leg_time.end());
  }
  if (!c.leg_distance.empty()) {
    c.min_distance = *std::min_element(c.leg_distance.begin(), c.leg_distance.end());
    c.max_distance = *std::max_element(c.leg_distance.begin(), c.leg_distance.end());
  }
  return c;
}

namespace {

// The legs with d > 0, by d (then by index: deterministic).
std::vector<std::size_t> legs_by_distance(const PathCalibration& c) {
  std::vector<std::size_t> legs;
  for (std::size_t i = 0; i < c.leg_distance.size(); ++i)
    if (c.leg_distance[i] > 0) legs.push_back(i);
  std::stable_sort(legs.begin(), legs.end(), [&](std::size_t a, std::size_t b) {
    return c.leg_distance[a] < c.leg_distance[b];
  });
  return legs;
}

// Tertiles of d, when there are enough legs for three classes.
std::vector<double> class_bounds(const PathCalibration& c, const std::vector<std::size_t>& legs) {
  std::vector<double> bounds;
  const std::size_t classes = legs.size() >= 300 ? 3 : 1;
  for (std::size_t k = 1; k < classes; ++k)
    bounds.push_back(c.leg_distance[legs[legs.size() * k / classes]]);
  return bounds;
}

// The lower convex hull of the points, only its part falling by more than
// 1e-12 s a cell at each vertex, with the mean cost of a complete plan.
scheduling::PathProfile hull_profile(const std::vector<scheduling::Breakpoint>& points,
                                     double complete_at) {
  return scheduling::PathProfile::piecewise(scheduling::falling_hull(points, {.absolute = 1e-12}))
      .with_complete_at(complete_at);
}

}  // namespace

LegSpread leg_spread(const PathCalibration& c) {
  LegSpread spread;
  const std::vector<std::size_t> legs = legs_by_distance(c);
  if (legs.empty()) return spread;
  spread.class_bounds = class_bounds(c, legs);
  const std::size_t classes = spread.class_bounds.size() + 1;
  spread.budgets = c.expansions_per_cell;
  spread.legs.assign(classes, {});
  std::vector<std::vector<std::size_t>> members(classes);
  for (std::size_t i : legs) members[spread.class_of(c.leg_distance[i])].push_back(i);
  for (std::size_t cls = 0; cls < classes; ++cls) {
    const std::vector<std::size_t>& m = members[cls];
    const std::size_t n = std::min(kSpreadLegs, m.size());
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = m[k * m.size() / n];
      LegSpread::Leg leg;
      leg.complete = c.leg_complete[i];
      leg.distance = c.leg_distance[i];
      for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
        leg.travel.push_back(c.leg_travel[i][j] / (c.leg_distance[i] * c.travel_per_cell[j].value));
      spread.legs[cls].push_back(std::move(leg));
    }
  }
  return spread;
}

PathCalibration calibrate_path_profile(const PathCalibrationOptions& o) {
  std::vector<std::string> records;
  for (std::size_t w = 0; w < path_units(o); ++w) records.push_back(measure_path_unit(o, w));
  return reduce_path_units(o, records);
}

scheduling::PathProfile convex_profile(const PathCalibration& c, double expansion_cost) {
  std::vector<scheduling::Breakpoint> points;
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    points.push_back({c.expansions_per_cell[j] * expansion_cost, c.travel_per_cell[j].value});
  return hull_profile(points, c.expansions_ratio.value * expansion_cost);
}

ProfileClasses class_profiles(const PathCalibration& c, double expansion_cost) {
  ProfileClasses classes;
  const std::vector<std::size_t> legs = legs_by_distance(c);
  classes.bounds = class_bounds(c, legs);
  if (classes.bounds.empty()) return {};
  const std::size_t n = classes.bounds.size() + 1, budgets = c.expansions_per_cell.size();
  // Pooled per class as over all legs: sum T_i(e) / sum d_i, and the
  // expansions of complete plans per cell as a ratio of means.
  std::vector<std::vector<double>> travel(n, std::vector<double>(budgets, 0.0));
  std::vector<double> distance(n, 0.0), expansions(n, 0.0);
  for (const std::size_t i : legs) {
    const std::size_t k = classes.class_of(c.leg_distance[i]);
    distance[k] += c.leg_distance[i];
    expansions[k] += c.leg_complete[i] * c.leg_distance[i];
    for (std::size_t j = 0; j < budgets; ++j) travel[k][j] += c.leg_travel[i][j];
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<scheduling::Breakpoint> points;
    for (std::size_t j = 0; j < budgets; ++j)
      points.push_back({c.expansions_per_cell[j] * expansion_cost, travel[k][j] / distance[k]});
    classes.profiles.push_back(hull_profile(points, expansions[k] / distance[k] * expansion_cost));
  }
  return classes;
}

scheduling::PathProfile paper_profile(const PathCalibration& c, double expansion_cost,
                                      double speed) {
  return scheduling::PathProfile::paper(c.planned_ratio.value, c.unplanned_ratio.value,
                                        c.expansions_ratio.value * expansion_cost, speed);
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

// The landmark bound over the table of the grid tour_cells draws from.
LegMetric tour_landmarks(const TourCalibrationOptions& o) {
  if (o.map) return tour_metric(TourDistance::landmark, *o.map, o.landmarks);
  return tour_metric(TourDistance::landmark,
                     random_grid(o.width, o.height, o.density, o.seed * 7919), o.landmarks);
}

int locations_of(const TourCalibrationOptions& o, std::size_t unit) {
  return o.min_locations + static_cast<int>(unit / static_cast<std::size_t>(o.trials));
}

// The best of several local searches (2-opt's own optimum included): a
// reference beyond Held-Karp's reach.
template <class D>
double reference_length(const D& d, int n, double two_opt_optimum, std::uint64_t seed) {
  double best = two_opt_optimum;
  Rng rng(seed);
  for (int start = 0; start < 8; ++start) {
    Tour tour(n);
    for (int i = 0; i < n; ++i) tour[i] = i;
    std::vector<int> rest(tour.begin() + 1, tour.end());
    rng.shuffle(rest);
    std::copy(rest.begin(), rest.end(), tour.begin() + 1);
    OrOpt<D> search(d, tour, TourKind::open, {.neighbours = n - 1});
    search.step(std::numeric_limits<std::uint64_t>::max());
    best = std::min(best, search.best_length());
  }
  return best;
}

}  // namespace

std::size_t tour_units(const TourCalibrationOptions& o) {
  return static_cast<std::size_t>(o.max_locations - o.min_locations + 1) *
         static_cast<std::size_t>(o.trials);
}

std::vector<Cell> tour_cells(const TourCalibrationOptions& o) {
  if (o.map) return largest_component(*o.map);
  return largest_component(random_grid(o.width, o.height, o.density, o.seed * 7919));
}

// Record: n, optimum (or reference), then the length after 0, 1, ... exchanges.
std::string measure_tour_unit(const TourCalibrationOptions& o, std::size_t unit) {
  const int n = locations_of(o, unit);
  const auto t = static_cast<std::uint64_t>(unit % static_cast<std::size_t>(o.trials));
  const std::uint64_t seed = o.seed * 7919 + static_cast<std::uint64_t>(n) * 100003 + t;
  const std::shared_ptr<const std::vector<Cell>> cells =
      o.cells ? o.cells : std::make_shared<const std::vector<Cell>>(tour_cells(o));
  if (cells->size() < static_cast<std::size_t>(n))
    throw InputError("", 0, 0,
                     fmt::format("world has {} free cells in its largest component, need {} for "
                                 "the tour calibration",
                                 cells->size(), n),
                     InputError::Kind::world);
  // n distinct cells, uniformly, in the order drawn (the random tour).
  Rng rng(seed);
  std::vector<Cell> drawn;
  while (drawn.size() < static_cast<std::size_t>(n)) {
    const Cell c = (*cells)[static_cast<std::size_t>(rng.below(cells->size()))];
    if (std::find(drawn.begin(), drawn.end(), c) == drawn.end()) drawn.push_back(c);
  }
  // 2-opt minimises the tour distance; every length recorded (the curve, the
  // optimum, the spanning tree) is in the tour model's (the legs' metric):
  // what the schedulers will measure of the tour 2-opt finds. One table
  // lookup serves both.
  const bool search_landmarks = o.distance == TourDistance::landmark;
  const LegMetric landmarks =
      search_landmarks || o.landmark_metric ? tour_landmarks(o) : LegMetric{};
  const LegMetric searched = search_landmarks ? landmarks : LegMetric{};
  const DistanceMatrix d = tour_distances(drawn, o.landmark_metric ? landmarks : LegMetric{});
  const bool apart = searched.uses_landmarks() != o.landmark_metric;  // two distances
  const DistanceMatrix by_search = apart ? tour_distances(drawn, searched) : DistanceMatrix{};
  Tour initial(n);
  for (int i = 0; i < n; ++i) initial[i] = i;  // the random draw order is the random tour
  TwoOpt<DistanceMatrix> search(apart ? by_search : d, initial, TourKind::open);
  const auto length = [&] {
    return apart ? tour_length(d, search.best(), TourKind::open) : search.best_length();
  };
  std::vector<double> lengths{length()};
  for (;;) {
    const std::uint64_t before = search.work_done();
    const Outcome outcome = search.step(1);
    if (search.work_done() > before) lengths.push_back(length());
    if (outcome == Outcome::complete) break;
  }
  const double best = n <= kExactTourMaxLocations
                          ? held_karp(d, TourKind::open).length
                          : reference_length(d, n, lengths.back(), seed ^ 0x5eedULL);
  std::vector<double> record{static_cast<double>(n), best, spanning_tree_length(d)};
  record.insert(record.end(), lengths.begin(), lengths.end());
  return format_numbers(record);
}

std::vector<TourCalibrationRow> reduce_tour_units(const TourCalibrationOptions& o,
                                                  const std::vector<std::string>& records) {
  std::vector<TourCalibrationRow> rows;
  const double area = static_cast<double>(o.width) * o.height;
  const auto trials = static_cast<std::size_t>(o.trials);
  for (std::size_t first = 0; first + trials <= records.size(); first += trials) {
    const int n = locations_of(o, first);
    std::vector<double> optimal, local, exchanges, scaled, tree;
    std::vector<std::vector<double>> curves;  // per trial: length after 0, 1, ... exchanges
    double possible = 0;
    for (std::size_t u = first; u < first + trials; ++u) {
      std::vector<double> v = parse_numbers(records[u]);
      // n, optimum, spanning tree, then the length after 0, 1, ... exchanges.
      if (v.size() < 4 || v[0] != n) throw std::invalid_argument("malformed tour record");
      optimal.push_back(v[1]);
      tree.push_back(v[2]);
      local.push_back(v.back());
      exchanges.push_back(static_cast<double>(v.size() - 4));
      scaled.push_back(std::sqrt(n * area));
      possible += v[3] - v.back();
      curves.emplace_back(v.begin() + 3, v.end());
    }
    // F(k) pooled over trials (ratio of means), a finished trial staying at
    // its local optimum, for k up to twice the mean number of exchanges.
    const Estimate mean_exchanges = mean_of(exchanges);
    const auto horizon = static_cast<std::size_t>(2 * mean_exchanges.value) + 2;
    std::vector<double> fraction(horizon, 0.0);
    for (std::size_t k = 0; k < horizon; ++k) {
      double gained = 0;
      for (const auto& c : curves) gained += c.front() - c[std::min(k, c.size() - 1)];
      fraction[k] = possible > 0 ? gained / possible : 0;
    }
    TourCalibrationRow row;
    row.locations = n;
    row.exact = n <= kExactTourMaxLocations;
    row.kappa = ratio_of_means(optimal, scaled);
    row.limit_kappa = ratio_of_means(local, scaled);
    row.limit_tree = ratio_of_means(local, tree);
    row.lambda = fit_lambda(fraction);
    row.two_opt_ratio = ratio_of_means(local, optimal);
    row.exchanges = mean_exchanges;
    row.fraction = std::move(fraction);
    std::vector<double> residual;
    for (std::size_t i = 0; i < local.size(); ++i)
      if (tree[i] > 0) residual.push_back(local[i] / (row.limit_tree.value * tree[i]));
    std::sort(residual.begin(), residual.end());
    for (std::size_t q = 0; !residual.empty() && q < kResidualQuantiles; ++q)
      row.tree_residuals.push_back(at_quantile(
          residual, static_cast<double>(q) / static_cast<double>(kResidualQuantiles - 1)));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<TourCalibrationRow> calibrate_tour_profile(const TourCalibrationOptions& options) {
  TourCalibrationOptions o = options;
  if (!o.cells) o.cells = std::make_shared<const std::vector<Cell>>(tour_cells(o));
  std::vector<std::string> records;
  for (std::size_t u = 0; u < tour_units(o); ++u) records.push_back(measure_tour_unit(o, u));
  return reduce_tour_units(o, records);
}

}  // namespace courier
