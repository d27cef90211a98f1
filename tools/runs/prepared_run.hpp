// A scenario made ready to simulate: its world, the schedule its scheduler
// predicts, and the execution that will replay it. Shared by `run`, `step`
// and the tests.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "scheduling/schedule.hpp"
#include "sim/execution.hpp"
#include "sim/world.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/resolved_scenario.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct PreparedRun {
  // Precondition: `r` has a world (require_world).
  explicit PreparedRun(ResolvedScenario r)
      : resolved(std::move(r)), scenario(resolved.scenario()), world(*resolved.world()) {}
  PreparedRun(const PreparedRun&) = delete;
  PreparedRun& operator=(const PreparedRun&) = delete;

  const ResolvedScenario resolved;
  const Scenario& scenario;        // resolved's
  const World& world;              // resolved's
  scheduling::Schedule scheduled;  // the scheduler's plan, as it made it (check_feasible holds)
  // The prediction: `scheduled` with its legs re-timed by the waits their
  // spread expects (scenario_prediction, planning.hpp), or for a closed loop
  // its policy's forecast (closed_loop_forecast.hpp); the same slices.
  scheduling::Schedule schedule;
  std::optional<std::array<double, 2>> interval;  // its central 90% interval, if measured
  std::unique_ptr<Execution> execution;           // refers to `world`: keep them together
};

// Throws InputError for an abstract scenario (legs, no world): it "cannot
// be simulated; " and then `advice` ("use 'courier plan'").
void require_world(const Scenario& s, const std::string& advice);

// Throws InputError for bad scenarios (abstract ones included: they have no
// world, require_world).
std::unique_ptr<PreparedRun> prepare_run(ResolvedScenario resolved);
// The same for a scenario not resolved yet (its `profile: auto` is).
std::unique_ptr<PreparedRun> prepare_run(Scenario scenario);

// For schedulers that improve the tour (pr2, pr3), once the run is done: the
// completion Sched-1 predicts on the improved tour's actual legs (the leg
// table's last predicted end). predicted_completion stays the up-front one.
std::optional<double> predicted_after_improvement(const PreparedRun& run);

// What `plan --json` prints (docs/contracts.md): the prediction's schedule
// and interval, and the profile the scenario planned with.
Json plan_json(const Scenario& s, const Prediction& p);

// The simulated figures as JSON: the schedule's object (docs/contracts.md) plus
// `simulated_completion`, the error, and per leg the simulated record.
Json run_json(const PreparedRun& run);

// How far a run that may be unfinished has got (the stepper's view): the
// execution fills a leg's deliberation figures when its slice starts, so
// they count only once the slice has ended.
struct RunProgress {
  std::size_t slices_ended = SIZE_MAX;  // path-planning slices ended (legs are planned in order)
  bool tour_improved = true;            // tour improvement, if any, has ended
};

// The readable summary: per leg, distance, deliberation (scheduled, used,
// expansions), cells moved along the plan and by the fallback, predicted and
// simulated begin and end; the prediction error (predicted - simulated) /
// simulated. Mid-run, only what has happened: no simulated completion or
// error before the last delivery, no figures of a slice that has not ended.
std::string run_summary(const PreparedRun& run, const RunProgress& progress = {});

}  // namespace courier
