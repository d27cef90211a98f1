#include "tools/runs/prepared_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scheduling/scheduler.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/input_error.hpp"
#include "sim/landmarks.hpp"
#include "tools/io/json.hpp"
#include "tools/io/log.hpp"
#include "tools/io/record_writer.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prediction_interval.hpp"
#include "tools/scenario/profile_used.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace courier {

void require_world(const Scenario& s, const std::string& advice) {
  if (s.abstract())
    throw InputError(s.file, 0, 0,
                     "an abstract scenario (legs, no world) cannot be simulated; " + advice);
}

std::unique_ptr<PreparedRun> prepare_run(Scenario scenario) {
  require_world(scenario, "use 'courier plan'");
  return prepare_run(ResolvedScenario(std::move(scenario)));
}

std::unique_ptr<PreparedRun> prepare_run(ResolvedScenario resolved) {
  require_world(resolved.scenario(), "use 'courier plan'");
  auto run = std::make_unique<PreparedRun>(std::move(resolved));
  const Scenario& s = run->scenario;
  run->scheduled = plan_scenario(run->resolved);
  Prediction predicted = scenario_prediction(run->resolved, run->scheduled);
  run->schedule = std::move(predicted.schedule);
  run->interval = predicted.interval;
  ExecutionConfig config;
  config.speed = s.speed;
  config.expansion_cost = s.expansion_cost;
  config.exchange_cost = s.exchange_cost;
  config.motion = s.motion;
  config.carry_over = s.carry_over;
  config.monitoring_cost = s.monitoring_cost;
  const NamedPathPlanner* planner = find_path_planner(s.planner);
  if (planner == nullptr)
    throw InputError(
        s.file, 0, 0,
        "unknown path planner '" + s.planner + "' (expected one of: " + path_planner_list() + ")");
  config.planner = planner->make;
  config.metric = run->resolved.metric();
  if (planner->landmarks) {
    // The metric's table when it has one (the same world_landmarks).
    config.landmarks = config.metric.uses_landmarks()
                           ? config.metric.landmarks()
                           : world_landmarks(run->world.grid, s.landmarks);
    if (config.landmarks)
      log_debug("{}: {} landmarks, {} bytes of distances", s.file, config.landmarks->count(),
                config.landmarks->memory_bytes());
  }
  // Only a schedule that improves the tour measures one (a landmark table
  // is then built, or shared, for its 2-opt).
  if (run->schedule.tour_improvement > 0)
    config.tour_metric = scenario_tour_metric(s, run->world.grid);
  run->execution =
      std::make_unique<Execution>(run->world, deliberation_plan(run->schedule), config,
                                  replanner_for(run->resolved), rescheduler_for(run->resolved));
  return run;
}

namespace {

double relative_error(double predicted, double simulated) {
  return simulated > 0 ? (predicted - simulated) / simulated : 0.0;
}

}  // namespace

std::optional<double> predicted_after_improvement(const PreparedRun& run) {
  const Execution& e = *run.execution;
  if (!run.resolved.traits().needs_tour_profile || !e.done() || e.legs().empty())
    return std::nullopt;
  return e.legs().back().predicted_end;
}

Json plan_json(const Scenario& s, const Prediction& p) {
  Json j = schedule_json(p.schedule, p.interval);
  j["profile"] = to_json(profile_used(s));
  return j;
}

Json run_json(const PreparedRun& run) {
  const Execution& e = *run.execution;
  Json j = schedule_json(run.schedule, run.interval);
  Json legs = Json::array();
  for (const LegRecord& leg : e.legs()) {
    Json record;
    append_fields(record, leg_record_fields(), leg);
    legs.push_back(std::move(record));
  }
  j["profile"] = to_json(profile_used(run.scenario));
  j["simulation"] = {{"scenario", run.scenario.name},        {"seed", run.scenario.seed},
                     {"tour_exchanges", e.tour_exchanges()}, {"events", e.simulation().executed()},
                     {"violations", e.violations()},         {"legs", legs}};
  // pr2, pr3: predicted_completion is the up-front prediction; after the
  // tour is improved, Sched-1 on its actual legs predicts again.
  if (const std::optional<double> after = predicted_after_improvement(run))
    j["predicted_after_improvement"] = *after;
  j["simulated_completion"] = e.simulated_completion();
  j["prediction_error"] =
      relative_error(run.schedule.predicted_completion, e.simulated_completion());
  return j;
}

namespace {

bool improves_tour(const PreparedRun& run) {
  return scheduling::traits(run.schedule.scheduler).needs_tour_profile;
}

// Which prediction the table's columns show: the scheduler's schedule up
// front, or Sched-1's re-planned on the improved tour (pr2, pr3); a closed
// loop's allotments as last decided; and what a gap between legs is.
std::string prediction_legend(const PreparedRun& run, bool tour_improved) {
  const Execution& e = *run.execution;
  const scheduling::SchedulerTraits& t = scheduling::traits(run.schedule.scheduler);
  std::string out = improves_tour(run) && tour_improved
                        ? "predicted begin and end: after tour improvement, Sched-1 re-planned on "
                          "the improved tour (the up-front schedule's legs: courier plan)"
                        : fmt::format("predicted begin and end: up front, {}'s schedule", t.name);
  bool waits = false;
  for (std::size_t i = 1; i < e.legs().size(); ++i)
    waits = waits || e.legs()[i].predicted_begin > e.legs()[i - 1].predicted_end + 1e-9;
  if (waits) {
    out += "; where a leg begins after the previous one ends, the robot waits for its plan";
    if (run.interval && !improves_tour(run))
      out += " (as long as the measured spread of legs expects)";
  }
  out += '\n';
  if (t.closed_loop())
    out += fmt::format(
        "scheduled: the closed loop's latest allotment ({} decision{}, each deciding again the "
        "legs not yet planned)\n",
        e.decisions(), e.decisions() == 1 ? "" : "s");
  return out;
}

// "(90%: LOW-HIGH)", or why there is none.
std::string interval_text(const PreparedRun& run) {
  return run.interval ? fmt::format("(90%: {:.1f}-{:.1f})", (*run.interval)[0], (*run.interval)[1])
                      : std::string("(no interval: the profile measured no spread of legs)");
}

// The predicted completion with its interval and, once the run is over, the
// simulated one against both: a miss of the point prediction that lies
// inside the interval is no failure, and the line says which it is.
std::string completion_line(const PreparedRun& run) {
  const Execution& e = *run.execution;
  const double predicted = run.schedule.predicted_completion;
  const bool improves = improves_tour(run);
  std::string out = fmt::format("completion: predicted {}{:.1f} s {}", improves ? "up front " : "",
                                predicted, interval_text(run));
  if (!e.done()) {
    const auto done = std::count_if(e.legs().begin(), e.legs().end(),
                                    [](const LegRecord& l) { return l.finished; });
    return out + fmt::format("; simulated not known yet (t = {:.2f} s, {} of {} legs done)\n",
                             e.now(), done, e.legs().size());
  }
  if (const std::optional<double> after = predicted_after_improvement(run))
    out += fmt::format(", after tour improvement {:.1f} s", *after);
  const double simulated = e.simulated_completion();
  out += fmt::format(", simulated {:.1f} s", simulated);
  if (run.interval)
    out += simulated >= (*run.interval)[0] && simulated <= (*run.interval)[1]
               ? ": inside the 90% interval"
               : ": outside the 90% interval";
  return out + fmt::format("; prediction error {:+.1f}% (predicted - simulated) / simulated{}\n",
                           100 * relative_error(predicted, simulated),
                           improves ? ", up front" : "");
}

}  // namespace

std::string run_summary(const PreparedRun& run, const RunProgress& progress) {
  const Execution& e = *run.execution;
  const Scenario& s = run.scenario;
  const World& w = run.world;
  // A finished run has nothing pending; mid-run, only what has happened shows.
  const bool over = e.done();
  const std::size_t slices_ended = over ? e.legs().size() : progress.slices_ended;
  const bool tour_improved = over || progress.tour_improved;
  std::string out = fmt::format(
      "scenario {} (seed {}): {} x {} world{}, {} deliveries, scheduler {}, profile {}\n", s.name,
      s.seed, w.grid.width(), w.grid.height(),
      s.world->map_file.empty() ? fmt::format(", obstacle density {}", s.world->obstacle_density)
                                : " from " + s.world->map_file,
      w.deliveries.size(), scheduling::traits(run.schedule.scheduler).name,
      to_string(profile_used(s)));
  if (run.schedule.tour_improvement > 0)
    out += fmt::format("tour improvement: {:.1f} s scheduled, {}\n", run.schedule.tour_improvement,
                       tour_improved ? fmt::format("{} exchanges", e.tour_exchanges())
                                     : std::string("not ended yet"));
  const std::string dash = "-";
  std::string groups = fmt::format("{:15} {:^34} {:^17} {:^19} {:^19}", "", "deliberation", "cells",
                                   "predicted (s)", "simulated (s)");
  out += groups.erase(groups.find_last_not_of(' ') + 1) + '\n';
  out += fmt::format("{:>4} {:>10} {:>13} {:>8} {:>11} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}\n",
                     "leg", "d (cells)", "scheduled (s)", "used (s)", "expansions", "planned",
                     "fallback", "begin", "end", "begin", "end");
  int planned = 0, fallback = 0;
  double deliberation = 0;
  for (std::size_t i = 0; i < e.legs().size(); ++i) {
    const LegRecord& leg = e.legs()[i];
    const bool deliberated = i < slices_ended;
    const double used = leg.realised_deliberation();
    out += fmt::format(
        "{:>4} {:>10} {:>13} {:>8} {:>11} {:>7}{} {:>8} {:>9.2f} {:>9.2f} {:>9} {:>9}\n", i + 1,
        leg.distance,
        std::isinf(leg.scheduled_allotment) ? std::string("full")
                                            : fmt::format("{:.2f}", leg.scheduled_allotment),
        deliberated ? fmt::format("{:.2f}", used) : dash,
        deliberated ? std::to_string(leg.expansions) : dash,
        leg.started ? std::to_string(leg.planned_cells) : dash,
        deliberated && leg.path_complete ? '*' : ' ',
        leg.started ? std::to_string(leg.fallback_cells) : dash, leg.predicted_begin,
        leg.predicted_end, leg.started ? fmt::format("{:.2f}", leg.begin) : dash,
        leg.finished ? fmt::format("{:.2f}", leg.end) : dash);
    if (leg.started) planned += leg.planned_cells, fallback += leg.fallback_cells;
    if (deliberated) deliberation += used;
  }
  out += "('*': path planned to completion; 'full': planned until complete";
  out += over ? ")\n" : "; '-': not happened yet)\n";
  out += prediction_legend(run, tour_improved);
  out += fmt::format(
      "totals{}: deliberation {:.2f} s, {} planned cells, {} fallback cells, {} event{}\n",
      over ? "" : " so far", deliberation, planned, fallback, e.simulation().executed(),
      e.simulation().executed() == 1 ? "" : "s");
  out += completion_line(run);
  for (const std::string& v : e.violations()) out += "INVARIANT VIOLATED: " + v + "\n";
  return out;
}

}  // namespace courier
