#include "tools/experiments/profile_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "tools/io/text_file.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/scenario_metric.hpp"

namespace courier {
namespace {

// 64-bit FNV-1a, as hex: a content hash for map bytes.
std::string fnv_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", v[i]);
  return s + "]";
}

}  // namespace

CalibrationSetup scenario_calibration_setup(const Scenario& s, int legs, int tour_trials,
                                            const Grid* map) {
  if (s.abstract())
    throw InputError(s.file, 0, 0, "an abstract scenario has no world to calibrate on");
  CalibrationSetup setup;
  setup.path.planner = s.planner;
  setup.path.landmarks = s.landmarks;
  setup.path.landmark_metric = uses_landmark_metric(s);
  const WorldSpec& w = *s.world;
  if (!w.map_file.empty()) {
    const std::string bytes = read_scenario_map(s);
    auto grid = std::make_shared<const Grid>(map != nullptr ? *map : parse_map(bytes, w.map_file));
    setup.path.width = grid->width();
    setup.path.height = grid->height();
    setup.path.map = std::move(grid);
    setup.map_name = std::filesystem::path(w.map_file).filename().string();
    setup.map_hash = fnv_hex(bytes);
  } else {
    setup.path.width = w.width;
    setup.path.height = w.height;
    setup.path.density = w.obstacle_density;
  }
  const int deliveries =
      s.delivery_cells.empty() ? s.delivery_count : static_cast<int>(s.delivery_cells.size());
  // Legs per world as the scenario drives them, but at least 12 a world
  // (tiny tours would need many worlds) and at most `legs`.
  // Small worlds hold fewer: at most a quarter of their free cells.
  double free_cells = setup.path.width * setup.path.height * (1 - setup.path.density);
  if (setup.path.map) {
    free_cells = 0;
    for (std::size_t i = 0; i < setup.path.map->size(); ++i)
      free_cells += setup.path.map->blocked(setup.path.map->cell(i)) ? 0 : 1;
  }
  const int room = std::max(2, static_cast<int>(free_cells / 4));
  setup.path.locations_per_world =
      std::min(std::clamp(deliveries, 12, std::max(12, legs)), room) + 1;
  setup.path.legs = legs;
  setup.path.speed = s.speed;
  setup.path.motion = s.motion;
  setup.expansion_cost = s.expansion_cost;
  setup.tour.trials = tour_trials;
  setup.tour.distance = setup.path.tour_distance = tour_distance_of(s);
  setup.tour.landmarks = s.landmarks;
  setup.tour.landmark_metric = setup.path.landmark_metric;
  // (Up to 30 locations the same as earlier versions, so their cache keys stand.)
  setup.tour.max_locations =
      std::clamp(deliveries + 1, setup.tour.min_locations, kMaxScenarioTourLocations);
  link_tour_options(setup);
  return setup;
}

void link_tour_options(CalibrationSetup& setup) {
  setup.tour.width = setup.path.width;
  setup.tour.height = setup.path.height;
  setup.tour.density = setup.path.density;
  setup.tour.map = setup.path.map;
  setup.tour.seed = setup.path.seed;
}

std::string calibration_fingerprint(const CalibrationSetup& setup) {
  const PathCalibrationOptions& p = setup.path;
  std::string budgets;
  for (double e : p.expansions_per_cell) budgets += fmt::format("{},", e);
  return fmt::format(
             "calibrate v4 world={}x{} density={} map={} legs={} per_world={} seed={} speed={} "
             "motion={},{} budgets={} tour_trials={} locations={}..{} orders=random,improved",
             p.width, p.height, p.density, p.map ? setup.map_hash : "none", p.legs,
             p.locations_per_world, p.seed, p.speed, p.motion.unplanned_speed_factor,
             p.motion.wall_following_speed_factor, budgets, setup.tour.trials,
             setup.tour.min_locations, setup.tour.max_locations) +
         // A* keeps the keys it always had; another planner is part of the key,
         // and so are its landmarks when given.
         (p.planner == "astar" ? std::string() : " planner=" + p.planner) +
         (p.planner == "astar" || !p.landmarks ? std::string()
                                               : fmt::format(" landmarks={}", *p.landmarks)) +
         // Legs by the landmark bound, and its table (a map's hash is above).
         (p.landmark_metric ? fmt::format(" metric=landmarks:{}",
                                          p.landmarks ? std::to_string(*p.landmarks)
                                                      : fmt::format("default{}", kDefaultLandmarks))
                            : std::string()) +
         // Manhattan tours keep their keys; landmark ones are measured apart.
         (setup.tour.distance == TourDistance::manhattan ? std::string() : " tours=landmark");
}

namespace {

PathCalibrationOptions improved_options(const CalibrationSetup& setup) {
  PathCalibrationOptions improved = setup.path;
  improved.improved_order = true;
  return improved;
}

}  // namespace

std::size_t calibration_units(const CalibrationSetup& setup) {
  return 2 * path_units(setup.path) + tour_units(setup.tour);
}

std::string measure_calibration_unit(const CalibrationSetup& setup, std::size_t u) {
  const std::size_t p = path_units(setup.path);
  if (u < p) return measure_path_unit(setup.path, u);
  if (u < 2 * p) return measure_path_unit(improved_options(setup), u - p);
  return measure_tour_unit(setup.tour, u - 2 * p);
}

CalibrationResult reduce_calibration(const CalibrationSetup& setup,
                                     const std::vector<std::string>& records) {
  const auto p = static_cast<long>(path_units(setup.path));
  const PathCalibration c = reduce_path_units(setup.path, {records.begin(), records.begin() + p});
  const PathCalibration c2 =
      reduce_path_units(improved_options(setup), {records.begin() + p, records.begin() + 2 * p});
  std::vector<TourCalibrationRow> tour =
      reduce_tour_units(setup.tour, {records.begin() + 2 * p, records.end()});
  return {c,
          c2,
          std::move(tour),
          convex_profile(c, setup.expansion_cost),
          convex_profile(c2, setup.expansion_cost),
          paper_profile(c, setup.expansion_cost, setup.path.speed),
          class_profiles(c, setup.expansion_cost),
          class_profiles(c2, setup.expansion_cost)};
}

std::string profile_file_text(const CalibrationSetup& setup, const CalibrationResult& r) {
  const PathCalibrationOptions& o = setup.path;
  const PathCalibration& c = r.path;
  std::ostringstream y;
  y << "# Path-planning profile calibrated by `courier calibrate` (do not edit by hand).\n"
    << "# Expected travel seconds per cell y against deliberation seconds per cell x:\n"
    << "# the lower convex hull of the pooled sum(T_i) / sum(d_i) over " << c.legs << " legs;\n"
    << "# complete_at: the mean deliberation per cell of a plan run to completion.\n";
  y << "profile:\n  breakpoints:\n";
  for (const auto& b : r.convex.breakpoints()) y << fmt::format("    - [{}, {}]\n", b.x, b.y);
  y << fmt::format("  complete_at: {}\n", r.convex.complete_at());
  y << "# The same worlds with the deliveries in 2-opt's improved order: the legs\n"
    << "# driven after tour improvement (pr2, pr3) are shorter, with longer paths\n"
    << "# and slower fallback per cell.\n"
    << "improved_profile:\n  breakpoints:\n";
  for (const auto& b : r.improved_convex.breakpoints())
    y << fmt::format("    - [{}, {}]\n", b.x, b.y);
  y << fmt::format("  complete_at: {}\n", r.improved_convex.complete_at());
  auto classes = [&y](const char* key, const ProfileClasses& cls) {
    if (cls.profiles.empty()) return;
    y << key << ":\n  bounds: " << list(cls.bounds) << "\n  profiles:\n";
    for (const auto& p : cls.profiles) {
      y << "    - breakpoints:\n";
      for (const auto& b : p.breakpoints()) y << fmt::format("        - [{}, {}]\n", b.x, b.y);
      y << fmt::format("      complete_at: {}\n", p.complete_at());
    }
  };
  y << "# The same, conditioned on leg length: the legs in classes of d (their\n"
    << "# tertiles; class c holds bounds[c-1] < d <= bounds[c]), each class's own\n"
    << "# convex profile. Sched-1 plans each leg with its class's.\n";
  classes("profile_classes", r.classes);
  classes("improved_profile_classes", r.improved_classes);
  const auto& pp = *r.paper.paper_parameters();
  y << "# Tour improvement: D*(n) = kappa(n) sqrt(n W H) for n locations (start\n"
    << "# included), the length 2-opt converges to (its local optimum), and\n"
    << "# lambda(n) of the pooled 2-opt improvement 1 - e^{-lambda k}.\n"
    << "tour_model:\n  kappa:\n";
  for (const auto& t : r.tour)
    y << fmt::format("    - [{}, {}]\n", t.locations, t.limit_kappa.value);
  y << "  lambda:\n";
  for (const auto& t : r.tour) y << fmt::format("    - [{}, {}]\n", t.locations, t.lambda);
  y << "  # Given the locations: D*(n) = spanning_tree_ratio(n) x the length of their\n"
    << "  # minimum spanning tree (what the planner uses when it knows them).\n"
    << "  spanning_tree_ratio:\n";
  for (const auto& t : r.tour)
    y << fmt::format("    - [{}, {}]\n", t.locations, t.limit_tree.value);
  y << "  # Its spread: each trial's 2-opt local optimum over that, per n, at the\n"
    << "  # quantiles 0%, 5%, ..., 100% (prediction intervals resample it).\n"
    << "  spanning_tree_residuals:\n";
  for (const auto& t : r.tour) {
    std::vector<double> row{static_cast<double>(t.locations)};
    row.insert(row.end(), t.tree_residuals.begin(), t.tree_residuals.end());
    y << "    - " << list(row) << "\n";
  }
  auto write_spread = [&y](const char* key, const LegSpread& spread) {
    y << key << ":\n"
      << "  class_bounds: " << list(spread.class_bounds) << "\n"
      << "  budgets: " << list(spread.budgets) << "\n"
      << "  legs:\n";
    for (const auto& cls : spread.legs) {
      for (std::size_t k = 0; k < cls.size(); ++k) {
        std::vector<double> row{cls[k].complete};
        row.insert(row.end(), cls[k].travel.begin(), cls[k].travel.end());
        y << (k == 0 ? "    - - " : "      - ") << list(row) << "\n";
      }
    }
    y << "  distances:\n";
    for (const auto& cls : spread.legs) {
      std::vector<double> d;
      for (const LegSpread::Leg& leg : cls) d.push_back(leg.distance);
      y << "    - " << list(d) << "\n";
    }
  };
  y << "# Single legs around the profile (random order), for prediction intervals:\n"
    << "# per class of d (upper bounds), a sample of measured legs, each\n"
    << "# [expansions per cell of its complete plan, its travel over the profile's\n"
    << "# at each budget (expansions per cell)]; distances: each leg's d.\n";
  write_spread("spread", leg_spread(c));
  y << "# The same for the legs in 2-opt's improved order, around improved_profile.\n";
  write_spread("improved_spread", leg_spread(r.improved));
  y << "calibration:\n";
  if (o.map)
    y << fmt::format("  world: {{map: {}, map_hash: {}, width: {}, height: {}}}\n", setup.map_name,
                     setup.map_hash, o.width, o.height);
  else
    y << fmt::format("  world: {{width: {}, height: {}, obstacle_density: {}}}\n", o.width,
                     o.height, o.density);
  y << fmt::format("  legs: {}\n  seed: {}\n", c.legs, o.seed)
    << fmt::format("  expansion_cost: {}\n  speed: {}\n", setup.expansion_cost, o.speed)
    << fmt::format("  motion: {{unplanned_speed_factor: {}, wall_following_speed_factor: {}}}\n",
                   o.motion.unplanned_speed_factor, o.motion.wall_following_speed_factor)
    << fmt::format("  distance: {{min: {}, max: {}}}\n", c.min_distance, c.max_distance)
    << fmt::format("  paper_form: {{a: {}, b: {}, tau_pt: {}, speed: {}}}\n", pp.a, pp.b, pp.tau_pt,
                   pp.speed)
    << fmt::format("  expansions_per_cell: {}\n  expansions_per_cell_cv: {}\n",
                   c.expansions_ratio.value, c.expansions_cv)
    << fmt::format("  fallback_length_ratio: {}\n", c.unplanned_length_ratio.value)
    << fmt::format("  tour_trials: {}\n", setup.tour.trials)
    << fmt::format(
           "  # optimal length / sqrt(n W H): Held-Karp up to n = {}, best of local "
           "searches beyond\n  optimal_kappa:\n",
           kExactTourMaxLocations);
  for (const auto& t : r.tour) y << fmt::format("    - [{}, {}]\n", t.locations, t.kappa.value);
  return y.str();
}

}  // namespace courier
