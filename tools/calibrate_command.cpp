// courier calibrate: Monte Carlo over standard worlds -> a profile YAML.
#include <fmt/format.h>

#include <cmath>
#include <ostream>
#include <sstream>

#include "tools/calibration.hpp"
#include "tools/commands.hpp"
#include "tools/json_output.hpp"

namespace courier {
namespace {

struct CalibrateOptions {
  PathCalibrationOptions path;
  TourCalibrationOptions tour;
  double expansion_cost = 0.3;  // the scenarios' default
  std::string out;
};

std::string profile_yaml(const CalibrateOptions& o, const PathCalibration& c,
                         const scheduling::PathProfile& convex,
                         const scheduling::PathProfile& paper,
                         const std::vector<TourCalibrationRow>& tour) {
  std::ostringstream y;
  y << "# Path-planning profile calibrated by `courier calibrate` (do not edit by hand).\n"
    << "# Expected travel seconds per cell y against deliberation seconds per cell x:\n"
    << "# the lower convex hull of the pooled sum(T_i) / sum(d_i) over " << c.legs << " legs.\n";
  y << "profile:\n  breakpoints:\n";
  for (const auto& p : convex.breakpoints()) y << fmt::format("    - [{}, {}]\n", p.x, p.y);
  const auto& pp = *paper.paper_parameters();
  y << "# Tour improvement: D*(n) = kappa(n) sqrt(n W H) for n locations (start\n"
    << "# included), and lambda(n) of the pooled 2-opt improvement 1 - e^{-lambda k}.\n"
    << "tour_model:\n  kappa:\n";
  for (const auto& r : tour) y << fmt::format("    - [{}, {}]\n", r.locations, r.kappa);
  y << "  lambda:\n";
  for (const auto& r : tour) y << fmt::format("    - [{}, {}]\n", r.locations, r.lambda);
  y << "calibration:\n"
    << fmt::format("  world: {{width: {}, height: {}, obstacle_density: {}}}\n", o.path.width,
                   o.path.height, o.path.density)
    << fmt::format("  legs: {}\n  seed: {}\n", c.legs, o.path.seed)
    << fmt::format("  expansion_cost: {}\n  speed: {}\n", o.expansion_cost, o.path.speed)
    << fmt::format("  motion: {{unplanned_speed_factor: {}, wall_following_speed_factor: {}}}\n",
                   o.path.motion.unplanned_speed_factor, o.path.motion.wall_following_speed_factor)
    << fmt::format("  paper_form: {{a: {}, b: {}, tau_pt: {}, speed: {}}}\n", pp.a, pp.b, pp.tau_pt,
                   pp.speed)
    << fmt::format("  expansions_per_cell: {}\n  expansions_per_cell_cv: {}\n", c.expansions_ratio,
                   c.expansions_cv)
    << fmt::format("  fallback_length_ratio: {}\n", c.unplanned_length_ratio);
  return y.str();
}

void run_calibrate(const CalibrateOptions& o, Streams io) {
  const PathCalibration c = calibrate_path_profile(o.path);
  const scheduling::PathProfile convex = convex_profile(c, o.expansion_cost);
  const scheduling::PathProfile paper = paper_profile(c, o.expansion_cost, o.path.speed);
  TourCalibrationOptions tour_options = o.tour;
  tour_options.width = o.path.width;
  tour_options.height = o.path.height;
  tour_options.density = o.path.density;
  tour_options.seed = o.path.seed;
  const std::vector<TourCalibrationRow> tour = calibrate_tour_profile(tour_options);

  io.out << fmt::format("{} legs on {} x {} worlds, density {}, seed {}\n\n", c.legs, o.path.width,
                        o.path.height, o.path.density, o.path.seed);
  io.out << fmt::format("{:>12} {:>10} {:>14} {:>10}\n", "expansions/d", "x (s/cell)",
                        "travel/cell", "complete");
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    io.out << fmt::format("{:>12g} {:>10.4g} {:>14.5f} {:>9.1f}%\n", c.expansions_per_cell[j],
                          c.expansions_per_cell[j] * o.expansion_cost, c.travel_per_cell[j],
                          100 * c.complete_fraction[j]);
  io.out << fmt::format("\n{:<44} {:>10} {:>10}\n", "quantity", "ours", "paper");
  io.out << fmt::format("{:<44} {:>10.3f} {:>10}\n", "a: optimal path / d", c.planned_ratio,
                        "1.07");
  io.out << fmt::format("{:<44} {:>10.3f} {:>10}\n", "expansions / d (ratio of means)",
                        c.expansions_ratio, "1.1");
  io.out << fmt::format("{:<44} {:>10.3f} {:>10}\n", "b: fallback time / (d / v)",
                        c.unplanned_ratio, "about 3");
  io.out << fmt::format("{:<44} {:>10.3f} {:>10}\n", "fallback length / d",
                        c.unplanned_length_ratio, "-");
  io.out << fmt::format("{:<44} {:>10.3f} {:>10}\n", "CV of expansions per cell", c.expansions_cv,
                        "-");
  io.out << "\nconvex profile breakpoints [x, y]:";
  for (const auto& p : convex.breakpoints()) io.out << fmt::format(" [{:.4g}, {:.4g}]", p.x, p.y);
  io.out << '\n';
  io.out << fmt::format(
      "\ntour improvement ({} trials per n; open tours, Manhattan, 2-opt from "
      "a random order):\n{:>4} {:>8} {:>8} {:>14} {:>10} {:>14}\n",
      o.tour.trials, "n", "kappa", "lambda", "2-opt/optimum", "exchanges", "(0.61n-2)^1.1");
  for (const auto& r : tour)
    io.out << fmt::format("{:>4} {:>8.4f} {:>8.4f} {:>14.4f} {:>10.2f} {:>14.2f}\n", r.locations,
                          r.kappa, r.lambda, r.two_opt_ratio, r.exchanges,
                          std::pow(std::max(0.0, 0.61 * r.locations - 2), 1.1));
  io.out << "paper: 2-opt within 2% of optimal for n = 10..15; lambda = 0.29 at n = 24\n";
  if (!o.out.empty()) {
    write_file_atomically(o.out, profile_yaml(o, c, convex, paper, tour));
    io.out << "wrote " << o.out << '\n';
  }
}

}  // namespace

void add_calibrate_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Measure the path-planning profile by Monte Carlo over standard worlds");
  cmd->add_option("--width", o->path.width, "World width")->check(CLI::Range(2, 4096));
  cmd->add_option("--height", o->path.height, "World height")->check(CLI::Range(2, 4096));
  cmd->add_option("--density", o->path.density, "Obstacle density")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--legs", o->path.legs, "Legs to measure (at least 2,000 advised)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", o->path.seed, "Seed of the first world");
  cmd->add_option("--expansion-cost", o->expansion_cost, "Seconds per A* expansion")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--speed", o->path.speed, "Robot speed v, cells per second")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tour-trials", o->tour.trials, "Random tours per number of locations")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--out", o->out, "Write the profile YAML here (atomically)");
  cmd->callback([o, io] { run_calibrate(*o, io); });
}

}  // namespace courier
