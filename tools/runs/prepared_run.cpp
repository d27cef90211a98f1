#include "tools/runs/prepared_run.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sim/deliberation_plan.hpp"
#include "sim/input_error.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/planning.hpp"

namespace courier {

std::unique_ptr<PreparedRun> prepare_run(Scenario scenario) {
  if (scenario.abstract())
    throw InputError(
        scenario.file, 0, 0,
        "an abstract scenario (legs, no world) cannot be simulated; use 'courier plan'");
  auto run = std::make_unique<PreparedRun>();
  run->scenario = std::move(scenario);
  const Scenario& s = run->scenario;
  run->world = build_world(s);
  run->schedule =
      plan_legs(s, leg_distances(run->world.start, run->world.deliveries), &run->world.grid);
  ExecutionConfig config;
  config.speed = s.speed;
  config.expansion_cost = s.expansion_cost;
  config.exchange_cost = s.exchange_cost;
  config.motion = s.motion;
  config.carry_over = s.carry_over;
  const NamedPathPlanner* planner = find_path_planner(s.planner);
  if (planner == nullptr)
    throw InputError(s.file, 0, 0,
                     "unknown path planner '" + s.planner + "' (expected one of: " +
                         path_planner_list() + ")");
  config.planner = planner->make;
  run->execution = std::make_unique<Execution>(run->world, deliberation_plan(run->schedule), config,
                                               replanner_for(s));
  return run;
}

namespace {

double relative_error(double predicted, double simulated) {
  return simulated > 0 ? (predicted - simulated) / simulated : 0.0;
}

}  // namespace

Json run_json(const PreparedRun& run) {
  const Execution& e = *run.execution;
  Json j = schedule_json(run.schedule);
  Json legs = Json::array();
  for (const LegRecord& leg : e.legs()) {
    legs.push_back({{"from", to_json(leg.from)},
                    {"to", to_json(leg.to)},
                    {"distance", leg.distance},
                    {"scheduled_deliberation", std::isinf(leg.scheduled_allotment)
                                                   ? Json("until complete")
                                                   : Json(leg.scheduled_allotment)},
                    {"realised_deliberation", leg.deliberation_end - leg.deliberation_start},
                    {"expansions", leg.expansions},
                    {"path_complete", leg.path_complete},
                    {"planned_cells", leg.planned_cells},
                    {"fallback_cells", leg.fallback_cells},
                    {"predicted_begin", leg.predicted_begin},
                    {"predicted_end", leg.predicted_end},
                    {"begin", leg.begin},
                    {"end", leg.end}});
  }
  j["simulation"] = {{"scenario", run.scenario.name},        {"seed", run.scenario.seed},
                     {"tour_exchanges", e.tour_exchanges()}, {"events", e.simulation().executed()},
                     {"violations", e.violations()},         {"legs", legs}};
  j["simulated_completion"] = e.simulated_completion();
  j["prediction_error"] =
      relative_error(run.schedule.predicted_completion, e.simulated_completion());
  return j;
}

std::string run_summary(const PreparedRun& run) {
  const Execution& e = *run.execution;
  const Scenario& s = run.scenario;
  const World& w = run.world;
  std::string out = fmt::format(
      "scenario {} (seed {}): {} x {} world{}, {} deliveries, scheduler {}\n", s.name, s.seed,
      w.grid.width(), w.grid.height(),
      s.world->map_file.empty() ? fmt::format(", obstacle density {}", s.world->obstacle_density)
                                : " from " + s.world->map_file,
      w.deliveries.size(), run.schedule.scheduler);
  if (run.schedule.tour_improvement > 0)
    out += fmt::format("tour improvement: {:.4g} s scheduled, {} exchanges\n",
                       run.schedule.tour_improvement, e.tour_exchanges());
  out += fmt::format("{:>4} {:>5} {:>9} {:>9} {:>6} {:>7} {:>8} {:>9} {:>9} {:>9} {:>9}\n", "leg",
                     "d", "delib sch", "delib", "exp", "planned", "fallback", "pred beg",
                     "pred end", "sim beg", "sim end");
  int i = 1;
  int planned = 0, fallback = 0;
  double deliberation = 0;
  for (const LegRecord& leg : e.legs()) {
    const double used = leg.deliberation_end - leg.deliberation_start;
    out += fmt::format(
        "{:>4} {:>5} {:>9} {:>9.2f} {:>6} {:>6}{} {:>8} {:>9.2f} {:>9.2f} {:>9.2f} {:>9.2f}\n", i++,
        leg.distance,
        std::isinf(leg.scheduled_allotment) ? std::string("full")
                                            : fmt::format("{:.2f}", leg.scheduled_allotment),
        used, leg.expansions, leg.planned_cells, leg.path_complete ? '*' : ' ', leg.fallback_cells,
        leg.predicted_begin, leg.predicted_end, leg.begin, leg.end);
    planned += leg.planned_cells;
    fallback += leg.fallback_cells;
    deliberation += used;
  }
  const double predicted = run.schedule.predicted_completion;
  const double simulated = e.simulated_completion();
  out += fmt::format("('*': path planned to completion)\n");
  out +=
      fmt::format("totals: deliberation {:.2f} s, {} planned cells, {} fallback cells, {} events\n",
                  deliberation, planned, fallback, e.simulation().executed());
  out += fmt::format("completion: predicted {:.2f}, simulated {:.2f}, error {:+.1f}%\n", predicted,
                     simulated, 100 * relative_error(predicted, simulated));
  for (const std::string& v : e.violations()) out += "INVARIANT VIOLATED: " + v + "\n";
  return out;
}

}  // namespace courier
