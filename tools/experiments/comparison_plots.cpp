#include "tools/experiments/comparison_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <optional>

#include "scheduling/scheduler.hpp"
#include "tools/experiments/plot.hpp"
#include "tools/runs/prepared_run.hpp"

namespace courier {
namespace {

// Series styles: colours without yellow (hard to see on white), open markers
// so that overlapping points stay visible; 8 colours and 7 markers, so the
// first 56 series all differ.
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                    "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
constexpr int kPointTypes[] = {6, 4, 8, 12, 2, 1, 10};

const char* colour_of(std::size_t series) { return kColours[series % std::size(kColours)]; }

// The colour with gnuplot's transparency (#AARRGGBB, AA = 0 opaque).
std::string faint(std::size_t series) { return std::string("#c0") + (colour_of(series) + 1); }

// The same figures to `relative` (plan-first and greedy differ in the last digit).
bool coincide(const std::vector<double>& a, const std::vector<double>& b, double relative) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > relative * std::max({1.0, std::abs(a[i]), std::abs(b[i])}))
      return false;
  return true;
}

// gnuplot's single-quoted strings: a quote is doubled.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string scatter_script(const ComparisonSetup& setup, const ComparisonResult& r,
                           const std::vector<ComparisonSeries>& series) {
  std::string blocks, bars, points;
  double high = 0;
  bool intervals = false;
  for (std::size_t d = 0; d < series.size(); ++d) {
    const std::size_t k = series[d].schedulers.front();
    std::vector<std::vector<double>> rows;
    bool measured = false;
    for (std::size_t t = 0; t < r.simulated[k].size(); ++t) {
      rows.push_back({r.simulated[k][t], r.predicted[k][t], r.low[k][t], r.high[k][t]});
      high = std::max({high, r.simulated[k][t], r.predicted[k][t], r.high[k][t]});
      measured = measured || r.high[k][t] > r.low[k][t];
    }
    const std::string name = fmt::format("s{}", d);
    blocks += data_block(name, rows);
    // The bars under every series' points, faint, so that points stay legible.
    if (measured)
      bars += fmt::format(", ${} using 1:2:3:4 with yerrorbars ps 0 lw 0.6 lc rgb '{}' notitle",
                          name, faint(d));
    intervals = intervals || measured;
    points += fmt::format(", ${} using 1:2 with points pt {} ps 0.7 lw 1.2 lc rgb '{}' title {}",
                          name, kPointTypes[d % std::size(kPointTypes)], colour_of(d),
                          quoted(fmt::format("{} (bias {:+.1f}%)", series[d].name,
                                             100 * r.summaries[k].bias_fraction)));
  }
  return blocks +
         fmt::format(
             "set title 'Predicted against simulated completion ({} trials{})'\n"
             "set xlabel 'simulated completion (s)'\n"
             "set ylabel 'predicted completion (s)'\nset grid\nset bars small\n"
             "set key top left\nset xrange [0:{}]\nset yrange [0:{}]\n"
             "plot x with lines lc rgb 'gray' title 'predicted = simulated'",
             trial_count(setup), intervals ? "; bars: 90% prediction intervals" : "", high * 1.05,
             high * 1.05) +
         bars + points + "\n";
}

// The series' names as x tics 1, 2, ..., slanted when there are many.
std::string series_tics(const std::vector<ComparisonSeries>& series) {
  std::string tics;
  for (std::size_t d = 0; d < series.size(); ++d)
    tics += fmt::format("{}{} {}", d ? ", " : "", quoted(series[d].name), d + 1);
  return "set xtics (" + tics + ")" + (series.size() > 5 ? " rotate by -30 left" : "") + "\n";
}

std::string boxplot_script(const ComparisonSetup& setup, const ComparisonResult& r,
                           const std::vector<ComparisonSeries>& series) {
  std::string blocks, plots;
  for (std::size_t d = 0; d < series.size(); ++d) {
    const std::size_t k = series[d].schedulers.front();
    std::vector<std::vector<double>> rows;
    for (const double s : r.simulated[k]) rows.push_back({s});
    const std::string name = fmt::format("b{}", d);
    blocks += data_block(name, rows);
    plots += fmt::format("{}${} using ({}):1 with boxplot lw 1.2 lc rgb '{}' notitle",
                         d ? ", " : "", name, d + 1, colour_of(d));
  }
  return blocks +
         fmt::format(
             "set title 'Simulated completion per scheduler ({} trials)'\n"
             "set ylabel 'simulated completion (s)'\nset grid y\n"
             "set style boxplot outliers pointtype 6\nset style fill empty\n"
             "set boxwidth 0.5\nset xrange [0.4:{}]\nset yrange [0:*]\n",
             trial_count(setup), static_cast<double>(series.size()) + 0.6) +
         series_tics(series) + "plot " + plots + "\n";
}

std::string cdf_script(const ComparisonSetup& setup, const ComparisonResult& r,
                       const std::vector<ComparisonSeries>& series) {
  std::string blocks, plots;
  for (std::size_t d = 0; d < series.size(); ++d) {
    const std::size_t k = series[d].schedulers.front();
    std::vector<double> sorted = r.simulated[k];
    std::sort(sorted.begin(), sorted.end());
    // A step from 0 up to 1: the share of trials finished by each completion.
    std::vector<std::vector<double>> rows;
    if (!sorted.empty()) rows.push_back({sorted.front(), 0.0});
    for (std::size_t i = 0; i < sorted.size(); ++i)
      rows.push_back({sorted[i], static_cast<double>(i + 1) / static_cast<double>(sorted.size())});
    const std::string name = fmt::format("c{}", d);
    blocks += data_block(name, rows);
    plots += fmt::format("{}${} using 1:2 with steps lw 1.5 lc rgb '{}' title {}", d ? ", " : "",
                         name, colour_of(d), quoted(series[d].name));
  }
  return blocks +
         fmt::format(
             "set title 'Empirical distribution of simulated completion ({} trials)'\n"
             "set xlabel 'simulated completion (s)'\n"
             "set ylabel 'share of trials finished'\nset grid\n"
             "set key bottom right\nset yrange [0:1.02]\nset xrange [0:*]\n",
             trial_count(setup)) +
         "plot " + plots + "\n";
}

// The simulated processor slices and, per leg, when its last move along the
// planned path ended (the rest of the leg is the fallback navigator's).
struct SimulatedTimeline {
  struct Slice {
    double start = 0, end = 0;
    bool tour = false;
    int leg = 0;
  };
  std::vector<Slice> slices;
  std::vector<double> last_planned_move;  // per leg (0-based); the leg's begin if none
};

SimulatedTimeline simulate_timeline(PreparedRun& run) {
  SimulatedTimeline timeline;
  std::vector<std::optional<double>> planned(run.execution->legs().size());
  run.execution->set_trace([&](const TraceEvent& t) {
    if (const auto* path = std::get_if<PathSliceEnd>(&t.payload))
      timeline.slices.push_back({path->start, t.time, false, t.leg});
    if (const auto* tour = std::get_if<TourSliceEnd>(&t.payload))
      timeline.slices.push_back({tour->start, t.time, true, t.leg});
    const auto* move = std::get_if<Move>(&t.payload);
    if (move != nullptr && move->along_plan && t.leg >= 1)
      planned[static_cast<std::size_t>(t.leg - 1)] = t.time;
  });
  run.execution->run();
  const auto& legs = run.execution->legs();
  for (std::size_t i = 0; i < legs.size(); ++i)
    timeline.last_planned_move.push_back(planned[i].value_or(legs[i].begin));
  return timeline;
}

// The deliberation schedule of one trial (Figure 4): the processor's slices
// as planned and as used, the robot's legs as planned and as simulated
// (along the planned path, then by the fallback navigator).
std::string schedule_script(const ComparisonSetup& setup, std::size_t trial,
                            const SchedulerSpec& shown) {
  const auto run = prepare_run(trial_scenario(setup, trial, shown));
  const SimulatedTimeline simulated = simulate_timeline(*run);
  // Rows: [start, end, label, y]; one block per colour.
  constexpr double kPlannedProcessor = 4, kUsedProcessor = 3, kPlannedRobot = 2,
                   kSimulatedRobot = 1;
  std::vector<std::vector<double>> planning, tour, travel, along, fallback;
  for (const auto& slice : run->schedule.processor)
    (slice.kind == scheduling::SliceKind::tour ? tour : planning)
        .push_back({slice.start, slice.end, static_cast<double>(slice.leg + 1), kPlannedProcessor});
  for (const auto& slice : simulated.slices)
    (slice.tour ? tour : planning)
        .push_back({slice.start, slice.end, static_cast<double>(slice.leg), kUsedProcessor});
  for (std::size_t i = 0; i < run->schedule.legs.size(); ++i)
    travel.push_back({run->schedule.legs[i].begin, run->schedule.legs[i].end,
                      static_cast<double>(i + 1), kPlannedRobot});
  const auto& legs = run->execution->legs();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const double turn = std::clamp(simulated.last_planned_move[i], legs[i].begin, legs[i].end);
    if (turn > legs[i].begin)
      along.push_back({legs[i].begin, turn, static_cast<double>(i + 1), kSimulatedRobot});
    if (legs[i].end > turn)
      fallback.push_back({turn, legs[i].end, turn > legs[i].begin ? 0 : static_cast<double>(i + 1),
                          kSimulatedRobot});
  }
  // Leg numbers only on bars wide enough to hold them.
  const double narrowest =
      std::max(run->schedule.predicted_completion, run->execution->simulated_completion()) / 45;
  std::string data, plots, labels;
  const auto add = [&](const std::string& name, const std::vector<std::vector<double>>& rows,
                       const char* colour, const std::string& title) {
    if (rows.empty()) return;  // nothing of this kind: no legend entry either
    data += data_block(name, rows);
    plots += fmt::format(
        "{}${} using (($1+$2)/2):4:1:2:($4-0.3):($4+0.3) with boxxyerror lc rgb '{}' "
        "fs solid 1.0 border lc rgb 'white' title '{}'",
        plots.empty() ? "" : ", ", name, colour, title);
    labels += fmt::format(
        ", ${} using (($1+$2)/2):4:($3 > 0 && $2 - $1 > {} ? sprintf('%d', $3) : '') with labels "
        "tc rgb 'white' font ',9' notitle",
        name, narrowest);
  };
  add("planning", planning, "#1f77b4", "path planning");
  add("tour", tour, "#d62728", "tour improvement");
  add("travel", travel, "#2ca02c", "travel (planned)");
  add("along", along, "#ff7f0e", "simulated: along the plan");
  add("fallback", fallback, "#8c3b00", "simulated: fallback");
  return data +
         fmt::format("set title {}\n",
                     quoted(fmt::format("{}, trial {} (seed {}): predicted {:.1f} s, simulated "
                                        "{:.1f} s",
                                        shown.label(), trial, trial_seed(setup, trial),
                                        run->schedule.predicted_completion,
                                        run->execution->simulated_completion()))) +
         "set xlabel 'time (s)'\nset ytics ('robot (simulated)' 1, 'robot (planned)' 2, "
         "'processor (used)' 3, 'processor (planned)' 4)\nset yrange [0.4:4.6]\nset grid x\n"
         "set key outside bottom center horizontal maxrows 2\nset bmargin 7\nplot " +
         plots + labels + "\n";
}

}  // namespace

std::vector<ComparisonSeries> comparison_series(const ComparisonSetup& setup,
                                                const ComparisonResult& r, bool predicted_too) {
  std::vector<ComparisonSeries> series;
  for (std::size_t k = 0; k < setup.schedulers.size(); ++k) {
    const std::string label = setup.schedulers[k].label();
    const auto same = std::find_if(series.begin(), series.end(), [&](const ComparisonSeries& s) {
      const std::size_t first = s.schedulers.front();
      return coincide(r.simulated[first], r.simulated[k], 1e-9) &&
             (!predicted_too || coincide(r.predicted[first], r.predicted[k], 1e-3));
    });
    if (same == series.end()) {
      series.push_back({{k}, label});
    } else {
      same->schedulers.push_back(k);
      same->name += " = " + label;
    }
  }
  return series;
}

std::vector<std::string> write_comparison_plots(const ComparisonSetup& setup,
                                                const ComparisonResult& result,
                                                const ComparisonPlots& plots) {
  std::filesystem::create_directories(plots.folder);
  const std::vector<ComparisonSeries> points = comparison_series(setup, result, true),
                                      completions = comparison_series(setup, result, false);
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& script) {
    written.push_back(plots.folder + "/" + name);
    write_svg_plot(written.back(), script);
  };
  write("predicted-vs-simulated.svg", scatter_script(setup, result, points));
  write("completion-boxplot.svg", boxplot_script(setup, result, completions));
  write("completion-cdf.svg", cdf_script(setup, result, completions));
  std::size_t shown = 0;
  for (std::size_t k = 0; k < setup.schedulers.size(); ++k)
    if (setup.schedulers[k].traits().id == scheduling::SchedulerId::pr1 &&
        !setup.schedulers[k].paper_profile)
      shown = k;
  write("schedule.svg",
        schedule_script(setup, plots.schedule_trial,
                        setup.schedulers[plots.schedule_scheduler.value_or(shown)]));
  return written;
}

}  // namespace courier
