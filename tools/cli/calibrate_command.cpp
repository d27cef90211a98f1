// courier calibrate: Monte Carlo over standard worlds -> a profile YAML, a
// table against the paper's figures, and the profile plots.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <sstream>

#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "sim/path_planner.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/experiments/plot.hpp"
#include "tools/experiments/profile_calibration.hpp"
#include "tools/io/json.hpp"
#include "tools/io/log.hpp"
#include "tools/io/text_file.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace courier {
namespace {

struct CalibrateOptions {
  CalibrationSetup setup;  // path, tour, expansion cost (0.3: the scenarios' default)
  std::string scenario;    // --scenario: its kind of world instead of standard ones
  std::string out;
  std::string plots;
  BatchFlags batch;
  bool max_locations_given = false;  // --max-locations: kept with --scenario too
  std::optional<int> landmarks;      // --landmarks
  std::string tour_distance;         // --tour-distance ("": Manhattan)
  const PathCalibrationOptions& path() const { return setup.path; }
  const TourCalibrationOptions& tour() const { return setup.tour; }
};

std::string ci(const Estimate& e, int digits = 3) {
  return fmt::format("{:.{}f} +- {:.{}f}", e.value, digits, e.half_width, digits);
}

void print_tables(const CalibrateOptions& o, const PathCalibration& c,
                  const scheduling::PathProfile& convex,
                  const std::vector<TourCalibrationRow>& tour, std::ostream& out) {
  out << fmt::format(
      "{} legs on {} worlds of {} x {}, density {}, seed {}; 95% confidence "
      "intervals over worlds\n\n",
      c.legs, c.worlds, o.path().width, o.path().height, o.path().density, o.path().seed);
  out << fmt::format("{:>12} {:>10} {:>20} {:>10}\n", "expansions/d", "x (s/cell)",
                     "travel/cell (s)", "complete");
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    out << fmt::format("{:>12g} {:>10.4g} {:>20} {:>9.1f}%\n", c.expansions_per_cell[j],
                       c.expansions_per_cell[j] * o.setup.expansion_cost,
                       ci(c.travel_per_cell[j], 4), 100 * c.complete_fraction[j]);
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
      fmt::format("{:.3f}", c.expansions_ratio.value * o.setup.expansion_cost), "-",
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
      o.tour().trials, kExactTourMaxLocations, "n", "kappa", "D* kappa", "lambda",
      "2-opt / optimum", "exchanges", "(0.61n-2)^1.1");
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
                     o.setup.expansion_cost);
}

void write_plots(const CalibrateOptions& o, const PathCalibration& c,
                 const scheduling::PathProfile& convex, const scheduling::PathProfile& paper,
                 const scheduling::PathProfile& improved,
                 const std::vector<TourCalibrationRow>& tour, std::ostream& out) {
  std::filesystem::create_directories(o.plots);
  std::vector<std::vector<double>> measured, hull, one_slope;
  for (std::size_t j = 0; j < c.expansions_per_cell.size(); ++j)
    measured.push_back({c.expansions_per_cell[j] * o.setup.expansion_cost,
                        c.travel_per_cell[j].value, c.travel_per_cell[j].half_width});
  for (const auto& p : convex.breakpoints()) hull.push_back({p.x, p.y});
  const double right = c.expansions_per_cell.back() * o.setup.expansion_cost;
  hull.push_back({right, convex.breakpoints().back().y});
  std::vector<std::vector<double>> improved_hull;
  for (const auto& p : improved.breakpoints()) improved_hull.push_back({p.x, p.y});
  improved_hull.push_back(
      {c.expansions_per_cell.back() * o.setup.expansion_cost, improved.breakpoints().back().y});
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

void finish(const CalibrateOptions& o, const std::vector<std::string>& records, Streams io) {
  const CalibrationResult r = reduce_calibration(o.setup, records);
  print_tables(o, r.path, r.convex, r.tour, io.out);
  print_improved(o, r.improved, r.improved_convex, io.out);
  if (!o.plots.empty())
    write_plots(o, r.path, r.convex, r.paper, r.improved_convex, r.tour, io.out);
  if (!o.out.empty()) {
    write_file_atomically(o.out, profile_file_text(o.setup, r));
    io.out << "wrote " << o.out << '\n';
  }
}

// Fewer legs than this give wide intervals and a rough hull: a warning.
constexpr int kAdvisedLegs = 2000;

void run_calibrate(CalibrateOptions o, Streams io) {
  if (!o.out.empty()) check_output_path(o.out, "--out");
  if (!o.plots.empty()) check_output_path(o.plots, "--plots", /*folder=*/true);
  if (o.setup.path.legs < kAdvisedLegs)
    log_warn(
        "--legs {} is below the {} advised: the profile's intervals will be wide and its "
        "hull rough (the standard profile measured 12,000)",
        o.setup.path.legs, kAdvisedLegs);
  if (find_path_planner(o.setup.path.planner) == nullptr)
    throw InputError("--planner", 0, 0,
                     "unknown path planner '" + o.setup.path.planner +
                         "' (expected one of: " + path_planner_list() + ")",
                     InputError::Kind::usage);
  if (o.landmarks) {
    // Any planner: the legs, and the tour model's lengths with them, are
    // then measured by the landmark bound (d_L), as a scenario's would be.
    o.setup.path.landmarks = o.setup.tour.landmarks = o.landmarks;
    o.setup.path.landmark_metric = o.setup.tour.landmark_metric = *o.landmarks > 0;
  }
  if (o.tour_distance == "landmark") {
    if (!o.setup.path.landmark_metric)
      throw InputError("--tour-distance", 0, 0,
                       "landmark distance needs a landmark table: give --landmarks K, K > 0",
                       InputError::Kind::usage);
    o.setup.path.tour_distance = o.setup.tour.distance = TourDistance::landmark;
  }
  std::vector<ScenarioInput> inputs;  // the scenario's files, for the fingerprint
  if (!o.scenario.empty()) {
    const CalibrationSetup given = o.setup;
    o.setup = scenario_calibration_setup(load_scenario(o.scenario, inputs), given.path.legs,
                                         given.tour.trials);
    o.setup.path.seed = given.path.seed;
    if (o.max_locations_given) o.setup.tour.max_locations = given.tour.max_locations;
    o.setup.tour.min_locations = std::min(given.tour.min_locations, o.setup.tour.max_locations);
  }
  link_tour_options(o.setup);
  if (o.tour().min_locations > o.tour().max_locations)
    throw InputError("--min-locations", 0, 0, "must not exceed --max-locations");
  o.setup.tour.cells = std::make_shared<const std::vector<Cell>>(tour_cells(o.setup.tour));
  const std::size_t count = calibration_units(o.setup);
  const BatchOptions batch = batch_options(
      o.batch, job_fingerprint(calibration_fingerprint(o.setup), inputs), o.out, io.err, "units");
  const CalibrationSetup& setup = o.setup;
  const auto records = batch_records(
      o.batch, batch, count, [&](std::size_t u) { return measure_calibration_unit(setup, u); },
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
  CLI::Option* scenario =
      cmd->add_option("--scenario", o->scenario,
                      "Calibrate on this scenario's kind of world: its map (locations drawn "
                      "afresh per world) or random worlds of its size and density, with its "
                      "motion model, speed, expansion cost and deliveries per world (what "
                      "`profile: auto` computes)")
          ->type_name("FILE");
  const std::vector<CLI::Option*> world_options{
      cmd->add_option("--width", o->setup.path.width, "World width in cells, 2 to 4096")
          ->check(range_check(2, 4096))
          ->type_name("N"),
      cmd->add_option("--height", o->setup.path.height, "World height in cells, 2 to 4096")
          ->check(range_check(2, 4096))
          ->type_name("N"),
      cmd->add_option("--density", o->setup.path.density, "Obstacle density P, 0 to 0.9")
          ->check(range_check(0.0, 0.9))
          ->type_name("P"),
      cmd->add_option("--expansion-cost", o->setup.expansion_cost, "Seconds per A* expansion (> 0)")
          ->check(positive_number())
          ->type_name("S"),
      cmd->add_option("--speed", o->setup.path.speed, "Robot speed V, cells per second (> 0)")
          ->check(positive_number())
          ->type_name("V")};
  for (CLI::Option* w : world_options) scenario->excludes(w);
  cmd->add_option(
         "--legs", o->setup.path.legs,
         fmt::format("Legs to measure, 1 to 10^8 (at least {} advised: fewer warn)", kAdvisedLegs))
      ->check(range_check(1, 100000000))
      ->type_name("N");
  CLI::Option* planner =
      cmd->add_option("--planner", o->setup.path.planner,
                      "The anytime path planner to measure: astar, or one registered "
                      "(sim/path_planner.hpp); with --scenario, the scenario's")
          ->type_name("NAME")
          ->capture_default_str();
  planner->excludes(scenario);
  cmd->add_option("--landmarks", o->landmarks,
                  fmt::format("Landmarks of the world's table, 0 to {}: above 0 each leg is "
                              "measured by its landmark bound d_L, and a planner that reads "
                              "one (alt) gets it; default {}, fewer where the table would "
                              "pass 64 MiB",
                              kMaxLandmarks, kDefaultLandmarks))
      ->check(range_check(0, kMaxLandmarks))
      ->type_name("K")
      ->excludes(scenario);
  cmd->add_option("--tour-distance", o->tour_distance,
                  "What 2-opt and the tour model measure tours in: manhattan (default) or "
                  "landmark (needs --landmarks); with --scenario, the scenario's")
      ->check(CLI::IsMember({"manhattan", "landmark"}))
      ->type_name("NAME")
      ->excludes(scenario);
  cmd->add_option("--seed", o->setup.path.seed, "Seed of the first world")->type_name("N");
  cmd->add_option("--tour-trials", o->setup.tour.trials,
                  "Random tours per number of locations, 1 to 10^6")
      ->check(range_check(1, 1000000))
      ->type_name("N");
  cmd->add_option("--min-locations", o->setup.tour.min_locations,
                  "Fewest locations (start included) of the tour calibration, 3 to 200")
      ->check(range_check(3, 200))
      ->type_name("N");
  CLI::Option* max_locations =
      cmd->add_option("--max-locations", o->setup.tour.max_locations,
                      "Most locations of the tour calibration, 3 to 200 (exact optimum up to "
                      "16); with --scenario, default its locations (at most 60)")
          ->check(range_check(3, 200))
          ->type_name("N");
  cmd->add_option("--out", o->out,
                  "Write the profile YAML here (atomically; with --shard, the shard file). An "
                  "interrupted run resumes from OUT.partial")
      ->type_name("FILE");
  cmd->add_option("--plots", o->plots,
                  "Write path-profile.svg and tour-profile.svg (the paper's Figures 1 and 2) here")
      ->type_name("DIR");
  add_batch_flags(*cmd, o->batch, "--out");
  cmd->callback([o, io, max_locations] {
    o->max_locations_given = max_locations->count() > 0;
    run_calibrate(*o, io);
  });
}

}  // namespace courier
