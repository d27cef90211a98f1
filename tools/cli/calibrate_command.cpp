// courier calibrate: Monte Carlo over standard worlds -> a profile YAML, a
// table against the paper's figures, and the profile plots.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "sim/input_error.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/experiments/plot.hpp"
#include "tools/io/json.hpp"
#include "tools/io/log.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

struct CalibrateOptions {
  PathCalibrationOptions path;
  TourCalibrationOptions tour;
  double expansion_cost = 0.3;  // the scenarios' default
  std::string out;
  std::string plots;
  BatchFlags batch;
};

// What determines the records (not the expansion cost: records hold
// expansions, and seconds of travel only).
std::string fingerprint(const CalibrateOptions& o) {
  std::string budgets;
  for (double e : o.path.expansions_per_cell) budgets += fmt::format("{},", e);
  return fmt::format(
      "calibrate v1 world={}x{} density={} legs={} seed={} speed={} motion={},{} budgets={} "
      "tour_trials={} locations={}..{} orders=random,improved",
      o.path.width, o.path.height, o.path.density, o.path.legs, o.path.seed, o.path.speed,
      o.path.motion.unplanned_speed_factor, o.path.motion.wall_following_speed_factor, budgets,
      o.tour.trials, o.tour.min_locations, o.tour.max_locations);
}

std::string profile_yaml(const CalibrateOptions& o, const PathCalibration& c,
                         const scheduling::PathProfile& convex,
                         const scheduling::PathProfile& paper,
                         const scheduling::PathProfile& improved,
                         const std::vector<TourCalibrationRow>& tour) {
  std::ostringstream y;
  y << "# Path-planning profile calibrated by `courier calibrate` (do not edit by hand).\n"
    << "# Expected travel seconds per cell y against deliberation seconds per cell x:\n"
    << "# the lower convex hull of the pooled sum(T_i) / sum(d_i) over " << c.legs << " legs;\n"
    << "# complete_at: the mean deliberation per cell of a plan run to completion.\n";
  y << "profile:\n  breakpoints:\n";
  for (const auto& p : convex.breakpoints()) y << fmt::format("    - [{}, {}]\n", p.x, p.y);
  y << fmt::format("  complete_at: {}\n", convex.complete_at());
  y << "# The same worlds with the deliveries in 2-opt's improved order: the legs\n"
    << "# driven after tour improvement (pr2, pr3) are shorter, with longer paths\n"
    << "# and slower fallback per cell.\n"
    << "improved_profile:\n  breakpoints:\n";
  for (const auto& p : improved.breakpoints()) y << fmt::format("    - [{}, {}]\n", p.x, p.y);
  y << fmt::format("  complete_at: {}\n", improved.complete_at());
  const auto& pp = *paper.paper_parameters();
  y << "# Tour improvement: D*(n) = kappa(n) sqrt(n W H) for n locations (start\n"
    << "# included), the length 2-opt converges to (its local optimum), and\n"
    << "# lambda(n) of the pooled 2-opt improvement 1 - e^{-lambda k}.\n"
    << "tour_model:\n  kappa:\n";
  for (const auto& r : tour) y << fmt::format("    - [{}, {}]\n", r.locations, r.limit_kappa.value);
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
    << fmt::format("  expansions_per_cell: {}\n  expansions_per_cell_cv: {}\n",
                   c.expansions_ratio.value, c.expansions_cv)
    << fmt::format("  fallback_length_ratio: {}\n", c.unplanned_length_ratio.value)
    << fmt::format("  tour_trials: {}\n", o.tour.trials)
    << fmt::format(
           "  # optimal length / sqrt(n W H): Held-Karp up to n = {}, best of local "
           "searches beyond\n  optimal_kappa:\n",
           kExactTourMaxLocations);
  for (const auto& r : tour) y << fmt::format("    - [{}, {}]\n", r.locations, r.kappa.value);
  return y.str();
}

std::string ci(const Estimate& e, int digits = 3) {
  return fmt::format("{:.{}f} +- {:.{}f}", e.value, digits, e.half_width, digits);
}

void print_tables(const CalibrateOptions& o, const PathCalibration& c,
                  const scheduling::PathProfile& convex,
                  const std::vector<TourCalibrationRow>& tour, std::ostream& out) {
  out << fmt::format(
      "{} legs on {} worlds of {} x {}, density {}, seed {}; 95% confidence "
      "intervals over worlds\n\n",
      c.legs, c.worlds, o.path.width, o.path.height, o.path.density, o.path.seed);
  out << fmt::format("{:>12} {:>10} {:>20} {:>10}\n", "expansions/d", "x (s/cell)",
                     "travel/cell (s)", "complete");
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    out << fmt::format("{:>12g} {:>10.4g} {:>20} {:>9.1f}%\n", c.expansions_per_cell[j],
                       c.expansions_per_cell[j] * o.expansion_cost, ci(c.travel_per_cell[j], 4),
                       100 * c.complete_fraction[j]);
  out << fmt::format("\n{:<36} {:>16} {:>10}  {}\n", "quantity", "ours", "paper",
                     "why ours differ");
  auto row = [&](const std::string& q, const std::string& ours, const std::string& paper,
                 const std::string& why) {
    out << fmt::format("{:<36} {:>16} {:>10}  {}\n", q, ours, paper, why);
  };
  row("a: optimal path / d", ci(c.planned_ratio), "1.07", "agrees");
  row("expansions / d (ratio of means)", ci(c.expansions_ratio), "1.1",
      "Manhattan A*, 4-connected, p = 0.2, ties toward larger g: obstacles make");
  row("", "", "",
      "  f-ties and detours; 1.1 is below what any tie rule gave (2.9-3.4, "
      "docs/reference-figures.md)");
  row("  spread: CV of per-leg expansions/d", fmt::format("{:.3f}", c.expansions_cv), "-",
      "heavy right tail: why a mean alone mispredicts");
  row("b: fallback time / (d / v)", ci(c.unplanned_ratio), "about 3",
      "the motion model was chosen to give 3 (sim/motion_model.hpp)");
  row("  fallback length / d", ci(c.unplanned_length_ratio), "-", "");
  row("tau_pt = expansions/d * cost (s/cell)",
      fmt::format("{:.3f}", c.expansions_ratio.value * o.expansion_cost), "-",
      "complete_at of the convex profile");
  row("t0: seconds per 2-opt exchange", fmt::format("{}", "cost model"), "-",
      "every exchange is charged exchange_cost (scenario)");
  out << "\nconvex profile breakpoints [x, y]:";
  for (const auto& p : convex.breakpoints()) out << fmt::format(" [{:.4g}, {:.4g}]", p.x, p.y);
  out << fmt::format("\ncomplete_at {:.4g} s/cell\n", convex.complete_at());
  out << fmt::format(
      "\ntour improvement ({} trials per n; open tours, Manhattan, 2-opt from a random order;\n"
      "optimum by Held-Karp up to n = {}, beyond it the best of 8 Or-opt searches, marked *;\n"
      "kappa: optimal length / sqrt(n W H); D* kappa: 2-opt's local optimum, the profile's D*):\n"
      "{:>4} {:>18} {:>18} {:>8} {:>18} {:>16} {:>14}\n",
      o.tour.trials, kExactTourMaxLocations, "n", "kappa", "D* kappa", "lambda", "2-opt / optimum",
      "exchanges", "(0.61n-2)^1.1");
  for (const auto& r : tour)
    out << fmt::format("{:>3}{} {:>18} {:>18} {:>8.4f} {:>18} {:>16} {:>14.2f}\n", r.locations,
                       r.exact ? ' ' : '*', ci(r.kappa, 4), ci(r.limit_kappa, 4), r.lambda,
                       ci(r.two_opt_ratio, 4), ci(r.exchanges, 2),
                       std::pow(std::max(0.0, 0.61 * r.locations - 2), 1.1));
  out << "paper: 2-opt within 2% of optimal for n = 10..15 (ours: rows above, open Manhattan\n"
         "tours on a grid); exchanges (0.61n - 2)^1.1 (ours need 10-20% more); lambda = 0.29 at\n"
         "n = 24 (ours: the fit of the pooled gain towards 2-opt's own local optimum).\n";
}

void print_improved(const CalibrateOptions& o, const PathCalibration& c,
                    const scheduling::PathProfile& improved, std::ostream& out) {
  out << fmt::format(
      "\nlegs in 2-opt's improved order (the same worlds; what pr2 and pr3 drive):\n"
      "  a {}, b {}, expansions / d {}, mean d {:.1f}\n  convex profile:",
      ci(c.planned_ratio), ci(c.unplanned_ratio), ci(c.expansions_ratio),
      c.total_distance / c.legs);
  for (const auto& p : improved.breakpoints()) out << fmt::format(" [{:.4g}, {:.4g}]", p.x, p.y);
  out << fmt::format("\n  complete_at {:.4g} s/cell (expansion cost {})\n", improved.complete_at(),
                     o.expansion_cost);
}

void write_plots(const CalibrateOptions& o, const PathCalibration& c,
                 const scheduling::PathProfile& convex, const scheduling::PathProfile& paper,
                 const scheduling::PathProfile& improved,
                 const std::vector<TourCalibrationRow>& tour, std::ostream& out) {
  std::filesystem::create_directories(o.plots);
  std::vector<std::vector<double>> measured, hull, one_slope;
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    measured.push_back({c.expansions_per_cell[j] * o.expansion_cost, c.travel_per_cell[j].value,
                        c.travel_per_cell[j].half_width});
  for (const auto& p : convex.breakpoints()) hull.push_back({p.x, p.y});
  const double right = c.expansions_per_cell.back() * o.expansion_cost;
  hull.push_back({right, convex.breakpoints().back().y});
  std::vector<std::vector<double>> improved_hull;
  for (const auto& p : improved.breakpoints()) improved_hull.push_back({p.x, p.y});
  improved_hull.push_back(
      {c.expansions_per_cell.back() * o.expansion_cost, improved.breakpoints().back().y});
  for (const auto& p : paper.breakpoints()) one_slope.push_back({p.x, p.y});
  one_slope.push_back({right, paper.breakpoints().back().y});
  const std::string figure1 = o.plots + "/path-profile.svg";
  write_svg_plot(
      figure1,
      data_block("measured", measured) + data_block("hull", hull) + data_block("paper", one_slope) +
          data_block("improved", improved_hull) +
          fmt::format("set title 'Path planning: expected travel per cell after x s of A* per "
                      "cell ({} legs)'\n",
                      c.legs) +
          "set xlabel 'deliberation x (s per cell)'\nset ylabel 'expected travel (s per cell)'\n"
          "set logscale x 2\nset grid\nset key top right\n"
          "plot $measured using ($1 > 0 ? $1 : 0.02):2:3 with yerrorbars pt 7 ps 0.6 "
          "title 'measured sum(T)/sum(d), 95% CI (x = 0 drawn at 0.02)', "
          "$hull using ($1 > 0 ? $1 : 0.02):2 with lines lw 2 title 'convex profile (lower hull)', "
          "$paper using ($1 > 0 ? $1 : 0.02):2 with lines lw 2 dt 2 title 'paper one-slope fit', "
          "$improved using ($1 > 0 ? $1 : 0.02):2 with lines lw 1 dt 3 "
          "title 'convex, legs in 2-opt order (pr2, pr3)'\n");
  std::string curves, plots;
  int color = 0;
  for (const auto& r : tour) {
    if (r.locations != 8 && r.locations != 13 && r.locations != 16 && r.locations != 24 &&
        r.locations != 30)
      continue;
    std::vector<std::vector<double>> points;
    for (std::size_t k = 0; k < r.fraction.size(); ++k)
      points.push_back({static_cast<double>(k), r.fraction[k]});
    const std::string name = fmt::format("n{}", r.locations);
    ++color;
    curves += data_block(name, points);
    plots += fmt::format(
        "{}${} using 1:2 with points pt 7 ps 0.6 lc {} title 'n = {} measured, fit lambda = "
        "{:.3f}', "
        "1 - exp(-{} * x) with lines lc {} notitle",
        plots.empty() ? "plot " : ", ", name, color, r.locations, r.lambda, r.lambda, color);
  }
  const std::string figure2 = o.plots + "/tour-profile.svg";
  write_svg_plot(figure2, curves +
                              "set title 'Tour improvement: pooled fraction of the possible "
                              "gain after k 2-opt exchanges'\n"
                              "set xlabel 'exchanges k'\nset ylabel 'F(k)'\nset grid\n"
                              "set key bottom right\nset yrange [0:1.05]\n" +
                              plots + "\n");
  out << "wrote " << figure1 << " and " << figure2 << '\n';
}

// Units: the path worlds in the random order, the same worlds in 2-opt's
// improved order, then the tours.
PathCalibrationOptions improved_options(const CalibrateOptions& o) {
  PathCalibrationOptions improved = o.path;
  improved.improved_order = true;
  return improved;
}

void finish(const CalibrateOptions& o, const std::vector<std::string>& records, Streams io) {
  const auto p = static_cast<long>(path_units(o.path));
  const PathCalibration c = reduce_path_units(o.path, {records.begin(), records.begin() + p});
  const PathCalibration c2 =
      reduce_path_units(improved_options(o), {records.begin() + p, records.begin() + 2 * p});
  const std::vector<TourCalibrationRow> tour =
      reduce_tour_units(o.tour, {records.begin() + 2 * p, records.end()});
  const scheduling::PathProfile convex = convex_profile(c, o.expansion_cost);
  const scheduling::PathProfile improved = convex_profile(c2, o.expansion_cost);
  const scheduling::PathProfile paper = paper_profile(c, o.expansion_cost, o.path.speed);
  print_tables(o, c, convex, tour, io.out);
  print_improved(o, c2, improved, io.out);
  if (!o.plots.empty()) write_plots(o, c, convex, paper, improved, tour, io.out);
  if (!o.out.empty()) {
    write_file_atomically(o.out, profile_yaml(o, c, convex, paper, improved, tour));
    io.out << "wrote " << o.out << '\n';
  }
}

// Fewer legs than this give wide intervals and a rough hull: a warning.
constexpr int kAdvisedLegs = 2000;

void run_calibrate(CalibrateOptions o, Streams io) {
  if (!o.out.empty()) check_output_path(o.out, "--out");
  if (!o.plots.empty()) check_output_path(o.plots, "--plots", /*folder=*/true);
  if (o.path.legs < kAdvisedLegs)
    log_warn("--legs {} is below the {} advised: the profile's intervals will be wide and its "
             "hull rough (the standard profile measured 12,000)",
             o.path.legs, kAdvisedLegs);
  o.tour.width = o.path.width;
  o.tour.height = o.path.height;
  o.tour.density = o.path.density;
  o.tour.seed = o.path.seed;
  if (o.tour.min_locations > o.tour.max_locations)
    throw InputError("--min-locations", 0, 0, "must not exceed --max-locations");
  const std::size_t p = path_units(o.path);
  const std::size_t count = 2 * p + tour_units(o.tour);
  const std::string job = fingerprint(o);
  const BatchOptions batch = batch_options(o.batch, job, o.out, io.err, "units");
  const PathCalibrationOptions& path = o.path;
  const PathCalibrationOptions improved = improved_options(o);
  const TourCalibrationOptions& tour = o.tour;
  const auto records = batch_records(
      o.batch, batch, count,
      [&](std::size_t u) {
        return u < p       ? measure_path_unit(path, u)
               : u < 2 * p ? measure_path_unit(improved, u - p)
                           : measure_tour_unit(tour, u - 2 * p);
      },
      o.out, io.out);
  if (records) finish(o, *records, io);
  remove_journal(batch.journal);
}

}  // namespace

void add_calibrate_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Measure the path-planning and tour-improvement profiles by Monte Carlo over standard "
      "worlds; write a profile YAML (--out) and plots (--plots)");
  cmd->add_option("--width", o->path.width, "World width")->check(CLI::Range(2, 4096));
  cmd->add_option("--height", o->path.height, "World height")->check(CLI::Range(2, 4096));
  cmd->add_option("--density", o->path.density, "Obstacle density")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--legs", o->path.legs,
                  fmt::format("Legs to measure (at least {} advised: fewer warn)", kAdvisedLegs))
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", o->path.seed, "Seed of the first world");
  cmd->add_option("--expansion-cost", o->expansion_cost, "Seconds per A* expansion")
      ->check(positive_number());
  cmd->add_option("--speed", o->path.speed, "Robot speed v, cells per second")
      ->check(positive_number());
  cmd->add_option("--tour-trials", o->tour.trials, "Random tours per number of locations")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--min-locations", o->tour.min_locations,
                  "Fewest locations (start included) of the tour calibration")
      ->check(CLI::Range(3, 200));
  cmd->add_option("--max-locations", o->tour.max_locations,
                  "Most locations of the tour calibration (exact optimum up to 16)")
      ->check(CLI::Range(3, 200));
  cmd->add_option("--out", o->out,
                  "Write the profile YAML here (atomically; with --shard, the shard file). An "
                  "interrupted run resumes from OUT.partial")
      ->type_name("FILE");
  cmd->add_option("--plots", o->plots,
                  "Write path-profile.svg and tour-profile.svg (the paper's Figures 1 and 2) here")
      ->type_name("DIR");
  add_batch_flags(*cmd, o->batch, "--out");
  cmd->callback([o, io] { run_calibrate(*o, io); });
}

}  // namespace courier
