// courier compare: N trials under several schedulers, predicted against
// simulated completion; statistics on stdout, every trial as CSV, plots.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>

#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/comparison.hpp"
#include "tools/experiments/comparison_breakdown.hpp"
#include "tools/experiments/comparison_page.hpp"
#include "tools/experiments/comparison_plots.hpp"
#include "tools/experiments/comparison_sweep.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/experiments/plot.hpp"
#include "tools/io/json.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/planning.hpp"
#include "tools/scenario/profile_used.hpp"

namespace courier {
namespace {

// Trials when --trials is not given: the standard scenario's 200 (the
// results in docs/results.md), and 20 per scenario file: enough for intervals and
// verdicts, quick enough to try.
constexpr int kStandardTrials = 200;
constexpr int kFileTrials = 20;

struct CompareOptions {
  std::vector<std::string> scenarios;
  int trials = 0;  // 0: kStandardTrials for the standard scenario, kFileTrials per file
  std::optional<std::uint64_t> seed;
  std::string schedulers = "none,plan-first,greedy,pr1,pr2,pr3";
  std::optional<double> expansion_cost;
  std::string pairs;             // --pairs; empty: default_pairs
  std::vector<std::string> set;  // --set KEY=VALUE, applied to every template
  std::string sweep;             // --sweep KEY=A:B:STEP or KEY=V1,V2,...
  std::string csv;
  std::string plots;
  std::size_t plot_trial = 0;  // schedule.svg's trial
  std::string plot_scheduler;  // and scheduler (empty: pr1 if given, else the first)
  std::string html;
  std::string per_scenario;  // --per-scenario: the breakdown's CSV
  BatchFlags batch;
  bool resolved = false;  // --resolved
};

// Its profile for the CSV's column: profile_used's source, and its detail
// after a colon (auto:HASH, file:PATH).
std::string profile_column(const Scenario& s) {
  const ProfileUsed p = profile_used(s);
  return p.detail.empty() ? p.source : p.source + ":" + p.detail;
}

// The setup, and in `inputs` the files its templates are made of.
ComparisonSetup setup_of(const CompareOptions& o, std::vector<ScenarioInput>& inputs) {
  ComparisonSetup setup;
  if (!o.set.empty() && o.scenarios.empty())
    throw InputError("--set", 0, 0,
                     "--set edits scenario files: name one (the standard "
                     "scenario is not read from a file)",
                     InputError::Kind::usage);
  for (const std::string& file : o.scenarios) {
    // `profile: auto`: once per template; each trial resolves the rest.
    setup.templates.push_back(
        open_template(load_scenario(file, o.set, &inputs), {}, "compare needs grid scenarios")
            .scenario);
    setup.profile_sources.push_back(profile_column(setup.templates.back()));
  }
  if (setup.templates.empty()) {
    setup.templates.push_back(standard_scenario());
    setup.profile_sources.push_back("built-in");
  }
  setup.trials = o.trials > 0 ? o.trials : o.scenarios.empty() ? kStandardTrials : kFileTrials;
  setup.seed = o.seed;
  setup.expansion_cost = o.expansion_cost;
  std::stringstream list(o.schedulers);
  std::string name;
  while (std::getline(list, name, ',')) {
    try {
      setup.schedulers.push_back(parse_scheduler_spec(name));
    } catch (const std::invalid_argument& e) {
      throw InputError("--schedulers", 0, 0, e.what());
    }
  }
  if (setup.schedulers.empty()) throw InputError("--schedulers", 0, 0, "expected at least one");
  if (!o.pairs.empty()) {
    try {
      setup.pairs = parse_scheduler_pairs(o.pairs, setup.schedulers);
    } catch (const std::invalid_argument& e) {
      throw InputError("--pairs", 0, 0, e.what(), InputError::Kind::usage);
    }
  }
  return setup;
}

// What determines the records: the templates (in order) and every file they
// are made of, seeds, costs, schedulers, the program's version.
std::string fingerprint(const CompareOptions& o, const ComparisonSetup& setup,
                        const std::vector<ScenarioInput>& inputs) {
  std::string files, set;
  for (const std::string& f : o.scenarios) files += (files.empty() ? "" : ",") + f;
  for (const std::string& k : o.set) set += (set.empty() ? "" : "\n") + k;
  return job_fingerprint(
      fmt::format("compare v5 {} {} {} {} {} {}",
                  fingerprint_field("scenarios", files.empty() ? "standard" : files),
                  fingerprint_field("trials", std::to_string(setup.trials)),
                  fingerprint_field("seed", o.seed ? std::to_string(*o.seed) : "own"),
                  fingerprint_field(
                      "cost", o.expansion_cost ? fmt::format("{}", *o.expansion_cost) : "own"),
                  fingerprint_field("schedulers", o.schedulers), fingerprint_field("set", set)),
      inputs);
}

// How good the predictions are, per scheduler: the 90% interval's coverage,
// the per-trial error, R^2 and skill of predicted against simulated.
void print_prediction_quality(const ComparisonResult& r, std::ostream& out) {
  out << fmt::format("\n{:<14} {:>14} {:>16} {:>8} {:>7}\n", "prediction", "90% coverage",
                     "per-trial |err| %", "R^2", "skill");
  for (const SchedulerSummary& m : r.summaries)
    out << fmt::format("{:<14} {:>14} {:>16.1f} {:>8.3f} {:>7}\n", m.label,
                       m.coverage ? fmt::format("{:.1f}%", 100 * *m.coverage) : std::string("-"),
                       100 * m.trial_mae_fraction, m.r_squared,
                       m.skill ? fmt::format("{:.3f}", *m.skill) : std::string("-"));
  out << "coverage: trials whose simulated completion lies in the central 90% prediction "
         "interval (- : no measured spread); |err| = |predicted - simulated| / simulated; "
         "skill: per-trial |err| over that of always predicting the mean simulated completion "
         "(0 exact, 1 worthless: no closer than the mean; - : every trial simulated the same)\n";
  out << fmt::format("\n{:<14} {:>16} {:>20} {:>16}\n", "deliberation", "unused planning",
                     "halfway |err| of rest", "halfway bias");
  for (const SchedulerSummary& m : r.summaries)
    out << fmt::format(
        "{:<14} {:>16} {:>19.1f}% {:>+15.1f}%\n", m.label,
        m.unused_fraction ? fmt::format("{:.1f}%", 100 * *m.unused_fraction) : std::string("-"),
        100 * m.halfway_error, 100 * m.halfway_bias);
  out << "unused: 1 - path planning used / planning the up-front schedule set aside (- : none "
         "set aside); halfway: the time from the end of leg ceil(k/2) to the end as predicted "
         "there (closed loop: by its decision; open loop: its plan) against the simulated one\n";
  // The legs' travel by class of d, where the profile has measured classes.
  const SchedulerSummary* classed = nullptr;
  for (const SchedulerSummary& m : r.summaries)
    if (!m.leg_classes.empty()) classed = classed ? classed : &m;
  if (classed == nullptr) return;
  out << fmt::format("\n{:<14}", "leg travel");
  for (const LegClassError& c : classed->leg_classes)
    out << fmt::format(" {:>22}", c.to == 0     ? fmt::format("d > {:g}", c.from)
                                  : c.from == 0 ? fmt::format("d <= {:g}", c.to)
                                                : fmt::format("{:g} < d <= {:g}", c.from, c.to));
  out << "\n";
  for (const SchedulerSummary& m : r.summaries) {
    out << fmt::format("{:<14}", m.label);
    for (std::size_t c = 0; c < classed->leg_classes.size(); ++c) {
      const LegClassError* e = c < m.leg_classes.size() ? &m.leg_classes[c] : nullptr;
      out << fmt::format(" {:>22}",
                         e != nullptr && e->legs > 0
                             ? fmt::format("{:+.1f}% ({:.1f}%)", 100 * e->bias, 100 * e->absolute)
                             : std::string("-"));
    }
    out << "\n";
  }
  out << "leg travel: bias (and MAE) of the legs' predicted travel, sum(predicted - simulated) "
         "/ sum(simulated), by class of d at the calibration's tertiles\n";
}

std::string join(const std::vector<std::string>& labels) {
  std::string text;
  for (const std::string& l : labels) text += (text.empty() ? "" : ", ") + l;
  return text;
}

// The paired differences; nothing without pairs. Schedulers whose trials
// all simulate the same are said to be identical, and pairs of a tour
// improver with one that keeps the given order are noted.
void print_pairs(const ComparisonResult& r, bool intervals, std::ostream& out) {
  if (r.pairs.empty()) return;
  auto pm = [&](double half_width) {
    return intervals ? fmt::format("+- {:<6.1f}", half_width) : std::string(9, ' ');
  };
  out << fmt::format("\n{:<26} {:>22} {:>9} {:>8}  {}\n", "paired (simulated)",
                     "mean difference s (95%)", "diff %", "wins", "verdict");
  std::vector<std::string> improve, keep;
  auto add = [](std::vector<std::string>& to, const std::string& label) {
    if (std::find(to.begin(), to.end(), label) == to.end()) to.push_back(label);
  };
  for (const PairedComparison& c : r.pairs) {
    if (c.identical) {
      out << fmt::format("{:<26} {:>22}  identical on every trial\n", c.a + " vs " + c.b, "");
      continue;
    }
    out << fmt::format("{:<26} {:>12.1f} {} {:>+8.1f}% {:>7.1f}%  {}\n", c.a + " vs " + c.b,
                       c.difference.value, pm(c.difference.half_width), 100 * c.difference_fraction,
                       100 * c.win_rate,
                       !intervals ? "none (1 trial; use --trials 2 or more)"
                       : c.difference.value + c.difference.half_width < 0 ? "better"
                       : c.no_worse()                                     ? "no worse (within CI)"
                                                                          : "WORSE");
    if (c.tour_order_differs()) {
      add(improve, c.a_improves_tour ? c.a : c.b);
      add(keep, c.a_improves_tour ? c.b : c.a);
    }
  }
  out << "difference = mean(simulated a - simulated b): negative when a finishes first; wins: "
         "trials a finishes first (ties count half)\n";
  if (improve.empty()) return;
  const bool one = improve.size() == 1 && keep.size() == 1;
  out << fmt::format("note: {} {} the tour order, {} {} it; {} tour ordering\n", join(improve),
                     improve.size() == 1 ? "improves" : "improve", join(keep),
                     keep.size() == 1 ? "keeps" : "keep",
                     one ? "the difference includes" : "the differences between them include");
}

void print_report(const ComparisonSetup& setup, const ComparisonResult& r, std::ostream& out) {
  const Scenario first = trial_scenario(
      setup, 0, {std::string(scheduling::traits(scheduling::SchedulerId::pr1).name), false});
  const scheduling::PathProfile profile =
      scenario_profile(first, scheduling::ProfileVariant::given_order);  // pr1's
  const auto& p = profile.breakpoints();
  const double mean_slope =
      profile.complete_at() > 0 ? (p.front().y - p.back().y) / profile.complete_at() : 0;
  out << fmt::format(
      "{} trials ({} template{}, seeds from {}), expansion cost {} s: profile first slope {:.2f}, "
      "mean slope to a complete plan (the paper's c) {:.2f}\n\n",
      trial_count(setup), setup.templates.size(), setup.templates.size() == 1 ? "" : "s",
      trial_seed(setup, 0), first.expansion_cost, profile.segments() ? profile.slope(0) : 0.0,
      mean_slope);
  // One trial has no spread: no interval, no verdict.
  const bool intervals = trial_count(setup) >= 2;
  auto pm = [&](double half_width, int width) {
    return intervals ? fmt::format("+- {:<{}.1f}", half_width, width) : std::string(width + 3, ' ');
  };
  out << fmt::format("{:<14} {:>18} {:>8} {:>10} {:>16} {:>8} {:>9} {:>7}\n", "scheduler",
                     "simulated s (95%)", "sd s", "predicted s", "bias s (95%)", "bias %", "MAE s",
                     "MAE %");
  for (const SchedulerSummary& m : r.summaries)
    out << fmt::format(
        "{:<14} {:>10.1f} {} {:>8.1f} {:>10.1f} {:>8.1f} {} {:>+7.1f}% {:>9.1f} {:>6.1f}%\n",
        m.label, m.simulated.value, pm(m.simulated.half_width, 5), m.simulated_sd,
        m.predicted.value, m.bias.value, pm(m.bias.half_width, 5), 100 * m.bias_fraction,
        m.mean_absolute_error, 100 * m.mae_fraction);
  out << "bias = mean(predicted - simulated): negative when the prediction is too early; "
         "MAE = mean |predicted - simulated|; % of the mean simulated completion\n";
  print_prediction_quality(r, out);
  print_pairs(r, intervals, out);
}

// --plots: the figures, with the trial and scheduler --plot-trial and
// --plot-scheduler choose for schedule.svg.
void write_plots(const CompareOptions& o, const ComparisonSetup& setup, const ComparisonResult& r,
                 std::ostream& out) {
  ComparisonPlots plots{o.plots, o.plot_trial, std::nullopt};
  if (plots.schedule_trial >= trial_count(setup))
    throw InputError(
        "--plot-trial", 0, 0,
        fmt::format("trial {} of {} (trials count from 0)", o.plot_trial, trial_count(setup)),
        InputError::Kind::usage);
  if (!o.plot_scheduler.empty()) {
    for (std::size_t k = 0; k < setup.schedulers.size(); ++k)
      if (setup.schedulers[k].label() == o.plot_scheduler) plots.schedule_scheduler = k;
    if (!plots.schedule_scheduler)
      throw InputError("--plot-scheduler", 0, 0, o.plot_scheduler + " is not in --schedulers",
                       InputError::Kind::usage);
  }
  std::string files;
  for (const std::string& f : write_comparison_plots(setup, r, plots))
    files += (files.empty() ? "" : ", ") + f;
  out << "wrote " << files << '\n';
}

// One comparison: its records (computed, merged or, with --shard, written
// as a shard: then nothing is returned), its report and its files.
std::optional<ComparisonResult> compare_once(const CompareOptions& o, Streams io) {
  std::vector<ScenarioInput> inputs;
  const ComparisonSetup setup = setup_of(o, inputs);
  if (o.resolved) {  // trial 0 as each scheduler resolves it
    std::optional<World> world;
    for (const SchedulerSpec& spec : setup.schedulers)
      io.out << describe(resolve_trial(setup, 0, spec, world));
    return std::nullopt;
  }
  const std::string job = fingerprint(o, setup, inputs);
  const std::size_t count = trial_count(setup);
  const BatchOptions batch = batch_options(o.batch, job, o.csv, io.err, "trials");
  const auto records = batch_records(
      o.batch, batch, count, [&](std::size_t t) { return run_trial(setup, t); }, o.csv, io.out);
  if (!records) return std::nullopt;  // a shard, written
  ComparisonResult result = summarise(setup, *records);
  print_report(setup, result, io.out);
  const std::vector<ScenarioBreakdown> breakdown = scenario_breakdown(setup, result);
  if (setup.templates.size() > 1) io.out << '\n' << scenario_breakdown_table(breakdown);
  if (!o.plots.empty()) write_plots(o, setup, result, io.out);
  if (!o.html.empty()) {
    write_file_atomically(o.html, comparison_page(setup, result));
    io.out << "wrote " << o.html << '\n';
  }
  if (!o.csv.empty()) {
    write_file_atomically(o.csv, comparison_csv(setup, result));
    io.out << "wrote " << o.csv << '\n';
  }
  if (!o.per_scenario.empty()) {
    write_file_atomically(o.per_scenario, scenario_breakdown_csv(breakdown));
    io.out << "wrote " << o.per_scenario << '\n';
  }
  remove_journal(batch.journal);
  return result;
}

// --sweep: a comparison per value, each with --set KEY=VALUE after the
// other settings and its files named for the point, then the table over the
// points and, with --plots, sweep.svg.
void run_sweep(const CompareOptions& o, Streams io) {
  if (!o.batch.shard.empty() || !o.batch.merge.empty())
    throw InputError("--sweep", 0, 0, "a sweep runs whole comparisons: no --shard or --merge",
                     InputError::Kind::usage);
  ComparisonSweep sweep;
  try {
    sweep = parse_sweep(o.sweep);
  } catch (const std::invalid_argument& e) {
    throw InputError("--sweep", 0, 0, e.what(), InputError::Kind::usage);
  }
  std::vector<ComparisonResult> points;
  for (std::size_t i = 0; i < sweep.values.size(); ++i) {
    CompareOptions point = o;
    point.sweep.clear();
    point.set.push_back(sweep.setting(i));
    if (!o.csv.empty()) point.csv = sweep_point_file(o.csv, sweep, i);
    if (!o.html.empty()) point.html = sweep_point_file(o.html, sweep, i);
    if (!o.per_scenario.empty()) point.per_scenario = sweep_point_file(o.per_scenario, sweep, i);
    if (!o.plots.empty()) point.plots = o.plots + "/" + sweep_point_tag(sweep, i);
    io.out << "== " << sweep.setting(i) << " ==\n";
    points.push_back(*compare_once(point, io));
    io.out << '\n';
  }
  io.out << fmt::format("sweep over {} ({} points; each a comparison of the same trials)\n",
                        sweep.key, points.size())
         << sweep_table(sweep, points);
  if (!o.plots.empty()) {
    const std::string plot = o.plots + "/sweep.svg";
    write_svg_plot(plot, sweep_plot_script(sweep, points));
    io.out << "wrote " << plot << '\n';
  }
}

void run_compare(const CompareOptions& o, Streams io) {
  if (!o.csv.empty()) check_output_path(o.csv, "--csv");
  if (!o.plots.empty()) check_output_path(o.plots, "--plots", /*folder=*/true);
  if (!o.html.empty()) check_output_path(o.html, "--html");
  if (!o.per_scenario.empty()) check_output_path(o.per_scenario, "--per-scenario");
  if (o.resolved && !o.sweep.empty())
    throw InputError("--resolved", 0, 0, "describes one comparison, not a --sweep",
                     InputError::Kind::usage);
  if (o.sweep.empty())
    compare_once(o, io);
  else
    run_sweep(o, io);
}

}  // namespace

void add_compare_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Simulate trials under several schedulers: predicted against simulated completion, "
      "paired differences and win rates, every trial as CSV (--csv), plots (--plots)");
  cmd->add_option("scenarios", o->scenarios,
                  "Grid scenario YAML files used as templates (default: the standard scenario, "
                  "64 x 64, p = 0.2, 12 deliveries)")
      ->type_name("FILE")
      ->default_str("");
  cmd->add_option("--trials", o->trials,
                  fmt::format("Trials per template, seeds seed, seed + 1, ... (default {} for the "
                              "standard scenario, {} per file; intervals and verdicts need 2)",
                              kStandardTrials, kFileTrials))
      ->check(range_check(1, 100000000))
      ->type_name("N")
      ->default_str("");
  cmd->add_option("--seed", o->seed, "Seed of the first trial (default: the template's own)")
      ->type_name("N");
  cmd->add_option("--schedulers", o->schedulers,
                  "Comma-separated, from: " + scheduling::scheduler_list() +
                      "; NAME:paper plans with the paper's one-slope fit to the calibrated "
                      "profile; a closed-loop NAME-cl is paired with NAME")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--pairs", o->pairs,
                  "The paired differences to print: A:B,C:D (schedulers of --schedulers) or "
                  "all (every unordered pair); default: the pairs compare's rules make (against "
                  "the baselines, open against closed loop, ...) and every scheduler against "
                  "the first one given")
      ->type_name("LIST");
  add_set_option(*cmd, o->set);
  add_resolved_flag(*cmd, o->resolved);
  cmd->add_option("--sweep", o->sweep,
                  "Compare at each value of a scenario key, KEY=A:B:STEP (A, A + STEP, ... up to "
                  "B) or KEY=V1,V2,...: each point is the comparison with --set KEY=VALUE (the "
                  "same trials), then a table over the points; --csv, --html and --plots files "
                  "are written per point (FILE.KEY=VALUE.csv, DIR/KEY=VALUE/), and --plots adds "
                  "DIR/sweep.svg")
      ->type_name("KEY=RANGE");
  cmd->add_option("--expansion-cost", o->expansion_cost,
                  "Seconds per A* expansion for every trial (> 0; the planning-cost regime)")
      ->check(positive_number())
      ->type_name("S");
  cmd->add_option("--csv", o->csv,
                  "Write every trial here, one row per trial and scheduler: " +
                      std::string(kComparisonCsvColumns) +
                      " (predicted_low, predicted_high: the prediction's 90% interval, both the "
                      "prediction where it was not measured; planning_used: seconds of path "
                      "planning; expansions: A* expansions; fallback_cells: cells moved by the "
                      "fallback navigator; tour_given, tour_driven: the tour's Manhattan length "
                      "in the order given and as driven; profile: built-in, auto:HASH (its cache "
                      "entry), inline, "
                      "paper "
                      "or the profile file; atomically; with --shard, the shard file). An "
                      "interrupted run resumes from CSV.partial")
      ->type_name("FILE");
  cmd->add_option("--plots", o->plots,
                  "Write here predicted-vs-simulated.svg (every trial, with its 90% interval as "
                  "a bar), completion-boxplot.svg and completion-cdf.svg (simulated completion "
                  "per scheduler) and schedule.svg (one trial's deliberation schedule), each "
                  "with its gnuplot script; schedulers identical on every trial are one series")
      ->type_name("DIR");
  cmd->add_option("--plot-trial", o->plot_trial,
                  "The trial schedule.svg shows (from 0; trial u is template u / trials, seed "
                  "seed + u % trials)")
      ->type_name("N");
  cmd->add_option("--plot-scheduler", o->plot_scheduler,
                  "The scheduler schedule.svg shows, as --schedulers spells it (default: pr1 if "
                  "given, else the first)")
      ->type_name("NAME")
      ->default_str("");
  cmd->add_option("--per-scenario", o->per_scenario,
                  "Write the breakdown per scenario and scheduler here as CSV: " +
                      std::string(kScenarioBreakdownCsvColumns) +
                      " (the text report prints it when several scenarios are given)")
      ->type_name("FILE");
  cmd->add_option("--html", o->html,
                  "Write a self-contained HTML page here: predicted against simulated for every "
                  "trial and scheduler, the per-scheduler summary and the paired differences")
      ->type_name("FILE");
  add_batch_flags(*cmd, o->batch, "--csv");
  cmd->callback([o, io] { run_compare(*o, io); });
}

}  // namespace courier
