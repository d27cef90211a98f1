#include "tools/experiments/comparison_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "tools/experiments/plot.hpp"

namespace courier {
namespace {

std::optional<double> number(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || at != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

int decimals(const std::string& text) {
  const std::size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = std::min(text.find(separator, from), text.size());
    parts.push_back(text.substr(from, at - from));
    if (at == text.size()) return parts;
    from = at + 1;
  }
}

std::vector<std::string> range_values(const std::string& text, const std::vector<std::string>& r) {
  const auto from = number(r[0]), to = number(r[1]), step = number(r[2]);
  if (!from || !to || !step)
    throw std::invalid_argument("`" + text + "`: expected numbers in A:B:STEP");
  if (!(*step > 0)) throw std::invalid_argument("`" + text + "`: STEP must be positive");
  if (*to < *from) throw std::invalid_argument("`" + text + "`: B is below A");
  const int places = std::max({decimals(r[0]), decimals(r[1]), decimals(r[2])});
  const double count = std::floor((*to - *from) / *step + 1e-9) + 1;
  if (count > static_cast<double>(kMaxSweepPoints))
    throw std::invalid_argument(fmt::format("`{}`: more than {} points", text, kMaxSweepPoints));
  std::vector<std::string> values;
  for (int i = 0; i < static_cast<int>(count); ++i)
    values.push_back(fmt::format("{:.{}f}", *from + i * *step, places));
  return values;
}

}  // namespace

ComparisonSweep parse_sweep(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("`" + text + "`: expected KEY=A:B:STEP or KEY=V1,V2,...");
  ComparisonSweep sweep;
  sweep.key = text.substr(0, equals);
  const std::string values = text.substr(equals + 1);
  const std::vector<std::string> range = split(values, ':');
  sweep.values = range.size() == 3 && values.find(',') == std::string::npos
                     ? range_values(text, range)
                     : split(values, ',');
  for (const std::string& v : sweep.values)
    if (v.empty()) throw std::invalid_argument("`" + text + "`: an empty value");
  if (sweep.values.size() > kMaxSweepPoints)
    throw std::invalid_argument(fmt::format("`{}`: more than {} points", text, kMaxSweepPoints));
  return sweep;
}

std::string sweep_point_tag(const ComparisonSweep& sweep, std::size_t point) {
  std::string tag = sweep.setting(point);
  for (char& c : tag)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '=' &&
        c != '-')
      c = '_';
  return tag;
}

std::string sweep_point_file(const std::string& file, const ComparisonSweep& sweep,
                             std::size_t point) {
  const std::filesystem::path path(file);
  const std::string name =
      path.stem().string() + "." + sweep_point_tag(sweep, point) + path.extension().string();
  return (path.parent_path() / name).string();
}

std::string sweep_table(const ComparisonSweep& sweep, const std::vector<ComparisonResult>& points) {
  const std::size_t width = std::max<std::size_t>(12, sweep.key.size());
  std::string out = fmt::format("{:<{}} {:<14} {:>19} {:>11} {:>17} {:>8} {:>9} {:>7}\n", sweep.key,
                                width, "scheduler", "simulated s (95%)", "predicted s",
                                "bias s (95%)", "bias %", "coverage", "skill");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const SchedulerSummary& m : points[i].summaries)
      out += fmt::format(
          "{:<{}} {:<14} {:>10.1f} +- {:<5.1f} {:>11.1f} {:>+8.1f} +- {:<5.1f} {:>+7.1f}% {:>9} "
          "{:>7}\n",
          sweep.values[i], width, m.label, m.simulated.value, m.simulated.half_width,
          m.predicted.value, m.bias.value, m.bias.half_width, 100 * m.bias_fraction,
          m.coverage ? fmt::format("{:.1f}%", 100 * *m.coverage) : std::string("-"),
          m.skill ? fmt::format("{:.3f}", *m.skill) : std::string("-"));
  bool paired = false;
  for (const ComparisonResult& p : points) paired = paired || !p.pairs.empty();
  if (!paired) return out;
  out += fmt::format("\n{:<{}} {:<26} {:>22} {:>9}\n", sweep.key, width, "paired (simulated)",
                     "mean difference s (95%)", "diff %");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const PairedComparison& c : points[i].pairs)
      out += c.identical
                 ? fmt::format("{:<{}} {:<26} {:>22}\n", sweep.values[i], width, c.a + " vs " + c.b,
                               "identical on every trial")
                 : fmt::format("{:<{}} {:<26} {:>12.1f} +- {:<6.1f} {:>+8.1f}%\n", sweep.values[i],
                               width, c.a + " vs " + c.b, c.difference.value,
                               c.difference.half_width, 100 * c.difference_fraction);
  return out;
}

std::string sweep_plot_script(const ComparisonSweep& sweep,
                              const std::vector<ComparisonResult>& points) {
  bool numeric = true;
  for (const std::string& v : sweep.values) numeric = numeric && number(v).has_value();
  auto x_of = [&](std::size_t i) { return numeric ? *number(sweep.values[i]) : double(i); };
  std::string script, plots, tics;
  if (!numeric) {
    for (std::size_t i = 0; i < sweep.values.size(); ++i)
      tics += fmt::format("{}'{}' {}", i ? ", " : "", sweep.values[i], i);
    script += "set xtics (" + tics + ")\n";
  }
  constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                      "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  const std::size_t schedulers = points.empty() ? 0 : points.front().summaries.size();
  std::string bias;
  for (std::size_t k = 0; k < schedulers; ++k) {
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const SchedulerSummary& m = points[i].summaries[k];
      const double scale = m.simulated.value > 0 ? 100 / m.simulated.value : 0;
      rows.push_back({x_of(i), m.simulated.value, m.simulated.half_width, m.predicted.value,
                      m.bias.value * scale, m.bias.half_width * scale});
    }
    const std::string name = fmt::format("s{}", k), colour = kColours[k % std::size(kColours)],
                      label = points.front().summaries[k].label;
    script += data_block(name, rows);
    plots += fmt::format(
        "{}${} using 1:2:3 with yerrorlines lw 1.5 pt 7 ps 0.6 lc rgb '{}' title '{} simulated', "
        "${} using 1:4 with lines dt 2 lw 1.2 lc rgb '{}' title '{} predicted'",
        plots.empty() ? "" : ", ", name, colour, label, name, colour, label);
    bias += fmt::format(
        "{}${} using 1:5:6 with yerrorlines lw 1.5 pt 7 ps 0.6 lc rgb '{}' "
        "title '{}'",
        bias.empty() ? "" : ", ", name, colour, label);
  }
  // Two panels over the same x: the completions, then the bias in % of the
  // simulated mean (0: unbiased).
  return script +
         fmt::format(
             "set multiplot layout 2,1 title 'Over {}: each point a paired comparison of the "
             "same trials'\n"
             "set lmargin 10\nset rmargin 24\nset grid\nset key outside right top\n"
             "set offsets graph 0.04, graph 0.04, 0, 0\n"
             "set ylabel 'mean completion (s)'\nset format x ''\n"
             "set title 'simulated (95% interval) and predicted'\nplot ",
             sweep.key) +
         plots +
         fmt::format(
             "\nset format x '% h'\nset xlabel '{}'\nset ylabel 'bias (% of simulated)'\n"
             "set title 'bias = mean(predicted - simulated), 95% interval'\n"
             "plot 0 with lines lc rgb 'gray' notitle, ",
             sweep.key) +
         bias + "\nunset multiplot\n";
}

}  // namespace courier
