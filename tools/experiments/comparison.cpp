#include "tools/experiments/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "scheduling/scheduler.hpp"
#include "tools/experiments/batch.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/default_profile.hpp"

namespace courier {
namespace {

using scheduling::SchedulerId;
using scheduling::SchedulerTraits;

}  // namespace

SchedulerSpec parse_scheduler_spec(const std::string& text) {
  SchedulerSpec spec;
  spec.scheduler = text;
  if (text.size() > 6 && text.substr(text.size() - 6) == ":paper") {
    spec.scheduler = text.substr(0, text.size() - 6);
    spec.paper_profile = true;
  }
  spec.row = scheduling::find_scheduler(spec.scheduler);
  if (spec.row != nullptr) return spec;
  throw std::invalid_argument("unknown scheduler `" + text + "`: expected one of " +
                              scheduling::scheduler_list() + ", optionally with :paper");
}

Scenario standard_scenario() {
  Scenario s;
  s.file = "(standard scenario)";
  s.name = "standard";
  s.world = WorldSpec{};  // 64 x 64, p = 0.2
  s.delivery_count = 12;
  return s;
}

std::size_t trial_count(const ComparisonSetup& setup) {
  return setup.templates.size() * static_cast<std::size_t>(setup.trials);
}

std::uint64_t trial_seed(const ComparisonSetup& setup, std::size_t trial) {
  const auto per = static_cast<std::size_t>(setup.trials);
  const Scenario& t = setup.templates[trial / per];
  return setup.seed.value_or(t.seed) + trial % per;
}

ResolvedScenario resolve_trial(const ComparisonSetup& setup, std::size_t trial,
                               const SchedulerSpec& spec, std::optional<World>& world) {
  Scenario s = trial_scenario(setup, trial, spec);
  if (!world && !s.abstract()) world = build_world(s);
  return ResolvedScenario(std::move(s), world);
}

Scenario trial_scenario(const ComparisonSetup& setup, std::size_t trial,
                        const SchedulerSpec& spec) {
  Scenario s = setup.templates[trial / static_cast<std::size_t>(setup.trials)];
  s.seed = trial_seed(setup, trial);
  s.scheduler = spec.scheduler;
  if (setup.expansion_cost) s.expansion_cost = *setup.expansion_cost;
  if (spec.paper_profile) s.profile = default_paper_profile(s.expansion_cost, s.speed);
  return s;
}

namespace {

// What a run did with its deliberation, and how well it foresaw the rest at
// the halfway arrival (the end of leg ceil(k / 2)).
void add_deliberation(const PreparedRun& run, TrialRecord& r) {
  for (const scheduling::LegPlan& leg : run.schedule.legs) r.scheduled += leg.deliberation;
  const std::vector<LegRecord>& legs = run.execution->legs();
  for (const LegRecord& leg : legs) r.planning_used += leg.realised_deliberation();
  if (legs.empty()) return;
  const LegRecord& half = legs[(legs.size() - 1) / 2];
  const double end = run.execution->simulated_completion();
  r.halfway_simulated = end - half.end;
  // Closed loop: what the decision there predicted; open loop: the plan's
  // own remaining time after that leg.
  r.halfway_predicted = half.completion_predicted_at_end
                            ? *half.completion_predicted_at_end - half.end
                            : legs.back().predicted_end - half.predicted_end;
}

// The legs' travel, predicted against simulated, by class of d: the
// calibration's tertiles (the spread's class bounds); nothing without them.
void add_leg_classes(const PreparedRun& run, TrialRecord& r) {
  // One table for every scheduler: the given-order legs' classes.
  const LegSpread* spread = run.resolved.model(scheduling::ProfileVariant::given_order).spread;
  if (spread == nullptr || spread->class_bounds.size() != kLegClasses - 1) return;
  std::copy(spread->class_bounds.begin(), spread->class_bounds.end(), r.class_bounds.begin());
  for (const LegRecord& leg : run.execution->legs()) {
    const double predicted = leg.predicted_end - leg.predicted_begin,
                 simulated = leg.end - leg.begin;
    LegClassSums& c = r.classes[spread->class_of(leg.distance)];
    c.legs += 1;
    c.predicted += predicted;
    c.simulated += simulated;
    c.absolute += std::abs(predicted - simulated);
  }
}

// Expansions, fallback cells and the tour's length as given and as driven.
void add_metrics(const PreparedRun& run, TrialRecord& r) {
  for (const LegRecord& leg : run.execution->legs()) {
    r.expansions += static_cast<double>(leg.expansions);
    r.fallback_cells += leg.fallback_cells;
    r.tour_driven += manhattan(leg.from, leg.to);  // (leg.distance is the metric's)
  }
  Cell at = run.world.start;
  for (const Cell& next : run.world.deliveries) {
    r.tour_given += manhattan(at, next);
    at = next;
  }
}

TrialRecord trial_record(const PreparedRun& run) {
  TrialRecord r;
  r.predicted = run.schedule.predicted_completion;
  r.simulated = run.execution->simulated_completion();
  // No measured spread (an inline or paper profile): a degenerate interval.
  const std::array<double, 2> interval =
      run.interval.value_or(std::array{r.predicted, r.predicted});
  r.predicted_low = interval[0];
  r.predicted_high = interval[1];
  add_deliberation(run, r);
  add_leg_classes(run, r);
  add_metrics(run, r);
  return r;
}

}  // namespace

std::string run_trial(const ComparisonSetup& setup, std::size_t trial) {
  std::vector<TrialRecord> records;
  // One world for all the schedulers of a trial: it depends on the scenario
  // and the trial's seed, never on the scheduler.
  std::optional<World> world;
  for (const SchedulerSpec& spec : setup.schedulers) {
    const auto run = prepare_run(resolve_trial(setup, trial, spec, world));
    run->execution->run();
    if (!run->execution->violations().empty())
      throw std::runtime_error(
          fmt::format("trial {} ({}): the simulation violated its invariants: {}", trial,
                      spec.label(), run->execution->violations().front()));
    records.push_back(trial_record(*run));
  }
  return trial_records_text(records);
}

std::vector<SchedulerPair> default_pairs(const std::vector<SchedulerSpec>& schedulers) {
  const std::size_t k = schedulers.size();
  std::vector<SchedulerPair> pairs;
  auto index_of = [&](SchedulerId id, bool paper) -> std::optional<std::size_t> {
    for (std::size_t s = 0; s < k; ++s)
      if (schedulers[s].traits().id == id && schedulers[s].paper_profile == paper) return s;
    return std::nullopt;
  };
  auto paired_already = [&](std::size_t a, std::size_t b) {
    return std::find(pairs.begin(), pairs.end(), SchedulerPair{a, b}) != pairs.end();
  };
  auto pair = [&](std::size_t a, std::size_t b) {
    if (!paired_already(a, b)) pairs.push_back({a, b});  // paired already, for another reason
  };
  for (std::size_t a = 0; a < k; ++a) {
    const SchedulerSpec& spec = schedulers[a];
    const SchedulerTraits& t = spec.traits();
    // Everything against the baselines (as planned with the calibrated profile).
    if (!t.baseline || spec.paper_profile)
      for (const SchedulerTraits& baseline : scheduling::schedulers())
        if (baseline.baseline)
          if (auto b = index_of(baseline.id, false)) pair(a, *b);
    // Tour improvers against Sched-1 on the tour as given, and against the
    // tour improvers listed before them (pr3 vs pr2).
    if (t.needs_tour_profile) {
      if (auto b = index_of(SchedulerId::pr1, spec.paper_profile)) pair(a, *b);
      for (std::size_t b = 0; b < a; ++b)
        if (schedulers[b].traits().needs_tour_profile &&
            schedulers[b].paper_profile == spec.paper_profile)
          pair(a, b);
    }
    if (spec.paper_profile)
      if (auto b = index_of(t.id, false)) pair(*b, a);
    // Closed loop against the same scheduler open loop; a monitored one
    // against the closed loop it monitors, and the myopic rule against the DP.
    if (t.closed_loop_of && t.monitor == scheduling::Monitor::none)
      if (auto b = index_of(*t.closed_loop_of, spec.paper_profile)) pair(a, *b);
    if (t.closed_loop_of && t.monitor != scheduling::Monitor::none)
      for (std::size_t b = 0; b < k; ++b) {
        const SchedulerTraits& u = schedulers[b].traits();
        if (b == a || u.closed_loop_of != t.closed_loop_of ||
            schedulers[b].paper_profile != spec.paper_profile)
          continue;
        if (u.monitor == scheduling::Monitor::none ||
            (t.monitor == scheduling::Monitor::myopic && u.monitor == scheduling::Monitor::dp))
          pair(a, b);
      }
  }
  // Then everything against the first scheduler given, unless paired with it either way.
  for (std::size_t a = 1; a < k; ++a)
    if (!paired_already(0, a)) pair(a, 0);
  return pairs;
}

std::vector<SchedulerPair> parse_scheduler_pairs(const std::string& text,
                                                 const std::vector<SchedulerSpec>& schedulers) {
  std::vector<SchedulerPair> pairs;
  if (text == "all") {
    for (std::size_t a = 1; a < schedulers.size(); ++a)
      for (std::size_t b = 0; b < a; ++b) pairs.push_back({a, b});
    if (pairs.empty()) throw std::invalid_argument("`all` needs at least two schedulers");
    return pairs;
  }
  auto index_of = [&](const std::string& label, const std::string& item) {
    for (std::size_t s = 0; s < schedulers.size(); ++s)
      if (schedulers[s].label() == label) return s;
    parse_scheduler_spec(label);  // an unknown name: its own message
    throw std::invalid_argument("`" + item + "`: " + label + " is not in --schedulers");
  };
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, comma - from);
    // The separator is the first ':' not starting a ":paper" suffix.
    std::size_t colon = item.find(':');
    if (colon != std::string::npos && item.compare(colon, 6, ":paper") == 0 &&
        (colon + 6 == item.size() || item[colon + 6] == ':'))
      colon = item.find(':', colon + 6);
    if (item.empty() || colon == std::string::npos || colon == 0 || colon + 1 == item.size())
      throw std::invalid_argument("`" + item +
                                  "`: expected A:B (schedulers of --schedulers) or all");
    const std::size_t a = index_of(item.substr(0, colon), item),
                      b = index_of(item.substr(colon + 1), item);
    if (a == b) throw std::invalid_argument("`" + item + "`: a scheduler paired with itself");
    if (std::find(pairs.begin(), pairs.end(), SchedulerPair{a, b}) == pairs.end())
      pairs.push_back({a, b});  // a pair named twice is printed once
    from = comma + 1;
  }
  return pairs;
}

namespace {

PairedComparison paired(const ComparisonSetup& setup, const ComparisonResult& r,
                        const SchedulerPair& pair) {
  const auto [a, b] = pair;
  PairedComparison p;
  p.a = setup.schedulers[a].label();
  p.b = setup.schedulers[b].label();
  std::vector<double> diff;
  double wins = 0;
  p.identical = true;
  for (std::size_t t = 0; t < r.simulated[a].size(); ++t) {
    const double d = r.simulated[a][t] - r.simulated[b][t];
    diff.push_back(d);
    wins += d < 0 ? 1.0 : d == 0 ? 0.5 : 0.0;
    // The same to rounding: schedulers that sum the same times in another
    // order (greedy and plan-first) differ in the last digit.
    const double scale = std::max({1.0, std::abs(r.simulated[a][t]), std::abs(r.simulated[b][t])});
    p.identical = p.identical && std::abs(d) <= 1e-9 * scale;
  }
  p.difference = mean_of(diff);
  const double base = r.summaries[b].simulated.value;
  p.difference_fraction = base > 0 ? p.difference.value / base : 0;
  p.win_rate = diff.empty() ? 0 : wins / static_cast<double>(diff.size());
  p.a_improves_tour = setup.schedulers[a].traits().needs_tour_profile;
  p.b_improves_tour = setup.schedulers[b].traits().needs_tour_profile;
  return p;
}

}  // namespace

namespace {

// Mean, spread, bias, errors, skill, the interval's coverage and R^2 of the
// predicted completions against the simulated ones, trial by trial.
void add_prediction_quality(const std::vector<TrialRecord>& trials,
                            const std::vector<double>& predicted,
                            const std::vector<double>& simulated, SchedulerSummary& m) {
  m.simulated = mean_of(simulated);
  m.simulated_sd = standard_deviation(simulated);
  m.predicted = mean_of(predicted);
  std::vector<double> error;
  double absolute = 0;
  for (std::size_t t = 0; t < simulated.size(); ++t) {
    error.push_back(predicted[t] - simulated[t]);
    absolute += std::abs(error.back());
  }
  m.bias = mean_of(error);
  m.mean_absolute_error = error.empty() ? 0 : absolute / static_cast<double>(error.size());
  m.bias_fraction = m.simulated.value > 0 ? m.bias.value / m.simulated.value : 0;
  m.mae_fraction = m.simulated.value > 0 ? m.mean_absolute_error / m.simulated.value : 0;
  // Per trial: the relative error (and that of predicting the mean), the
  // interval's coverage, R^2.
  const std::size_t n = trials.size();
  double relative = 0, relative_to_mean = 0, covered = 0, with_interval = 0, sse = 0, sst = 0;
  for (const TrialRecord& trial : trials) {
    const double sim = trial.simulated;
    relative += sim > 0 ? std::abs(trial.predicted - sim) / sim : 0;
    relative_to_mean += sim > 0 ? std::abs(m.simulated.value - sim) / sim : 0;
    sse += (trial.predicted - sim) * (trial.predicted - sim);
    sst += (sim - m.simulated.value) * (sim - m.simulated.value);
    if (trial.predicted_high > trial.predicted_low) {
      with_interval += 1;
      covered += trial.predicted_low <= sim && sim <= trial.predicted_high ? 1 : 0;
    }
  }
  m.trial_mae_fraction = n ? relative / static_cast<double>(n) : 0;
  m.r_squared = sst > 0 ? 1 - sse / sst : 0;
  if (relative_to_mean > 0) m.skill = relative / relative_to_mean;
  if (with_interval == static_cast<double>(n) && n > 0) m.coverage = covered / with_interval;
}

// Pooled over the trials: the deliberation left unused, the error from the
// halfway arrival on, and the legs' travel error per class of d.
void add_pooled_errors(const std::vector<TrialRecord>& trials, SchedulerSummary& m) {
  double scheduled = 0, used = 0, halfway_abs = 0, halfway_signed = 0;
  int halfway_n = 0;
  std::array<double, kLegClasses - 1> bounds{};
  std::array<LegClassSums, kLegClasses> sums{};
  for (const TrialRecord& trial : trials) {
    scheduled += trial.scheduled;
    used += trial.planning_used;
    if (bounds.back() == 0) bounds = trial.class_bounds;
    for (std::size_t c = 0; c < kLegClasses; ++c) {
      sums[c].legs += trial.classes[c].legs;
      sums[c].predicted += trial.classes[c].predicted;
      sums[c].simulated += trial.classes[c].simulated;
      sums[c].absolute += trial.classes[c].absolute;
    }
    if (trial.halfway_simulated > 0) {
      const double error = trial.halfway_predicted - trial.halfway_simulated;
      halfway_abs += std::abs(error) / trial.halfway_simulated;
      halfway_signed += error / trial.halfway_simulated;
      ++halfway_n;
    }
  }
  if (scheduled > 0) m.unused_fraction = std::max(0.0, 1 - used / scheduled);
  if (halfway_n > 0) {
    m.halfway_error = halfway_abs / halfway_n;
    m.halfway_bias = halfway_signed / halfway_n;
  }
  if (bounds.back() > 0)
    for (std::size_t c = 0; c < kLegClasses; ++c) {
      LegClassError e;
      e.from = c == 0 ? 0 : bounds[c - 1];
      e.to = c + 1 < kLegClasses ? bounds[c] : 0;
      e.legs = static_cast<std::size_t>(sums[c].legs);
      if (sums[c].simulated > 0) {
        e.bias = (sums[c].predicted - sums[c].simulated) / sums[c].simulated;
        e.absolute = sums[c].absolute / sums[c].simulated;
      }
      m.leg_classes.push_back(e);
    }
}

}  // namespace

ComparisonResult summarise(const ComparisonSetup& setup, const std::vector<std::string>& records) {
  const std::size_t k = setup.schedulers.size();
  ComparisonResult r;
  r.predicted.assign(k, {});
  r.simulated.assign(k, {});
  r.low.assign(k, {});
  r.high.assign(k, {});
  r.records.assign(k, {});
  for (const std::string& text : records) {
    const std::vector<TrialRecord> trial = parse_trial_records(text, k);
    for (std::size_t s = 0; s < k; ++s) {
      r.predicted[s].push_back(trial[s].predicted);
      r.simulated[s].push_back(trial[s].simulated);
      r.low[s].push_back(trial[s].predicted_low);
      r.high[s].push_back(trial[s].predicted_high);
      r.records[s].push_back(trial[s]);
    }
  }
  for (std::size_t s = 0; s < k; ++s) {
    SchedulerSummary m;
    m.label = setup.schedulers[s].label();
    add_prediction_quality(r.records[s], r.predicted[s], r.simulated[s], m);
    add_pooled_errors(r.records[s], m);
    r.summaries.push_back(m);
  }
  for (const SchedulerPair& p : setup.pairs ? *setup.pairs : default_pairs(setup.schedulers))
    r.pairs.push_back(paired(setup, r, p));
  return r;
}

namespace {

// Text that cannot split or quote a CSV field.
std::string csv_field(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '"' || c == '\n') c = '_';
  return text;
}

}  // namespace

std::string comparison_csv_columns() {
  std::string columns = "trial,scenario,seed,scheduler";
  for (const TrialField& f : trial_record_fields())
    if (f.csv) columns += "," + std::string(f.name);
  return columns + ",profile";
}

std::string comparison_csv(const ComparisonSetup& setup, const ComparisonResult& result) {
  std::string csv = comparison_csv_columns() + '\n';
  const std::size_t trials = result.simulated.empty() ? 0 : result.simulated.front().size();
  for (std::size_t t = 0; t < trials; ++t) {
    const Scenario& s = setup.templates[t / static_cast<std::size_t>(setup.trials)];
    const std::string name = csv_field(s.name.empty() ? s.file : s.name);
    const std::size_t at = t / static_cast<std::size_t>(setup.trials);
    const std::string profile =
        at < setup.profile_sources.size() ? csv_field(setup.profile_sources[at]) : "";
    for (std::size_t k = 0; k < setup.schedulers.size(); ++k) {
      csv += fmt::format("{},{},{},{}", t, name, trial_seed(setup, t), setup.schedulers[k].label());
      for (const TrialField& f : trial_record_fields())
        if (f.csv) csv += fmt::format(",{}", f.value(result.records[k][t]));
      csv += fmt::format(",{}\n", setup.schedulers[k].paper_profile ? "paper" : profile);
    }
  }
  return csv;
}

}  // namespace courier
