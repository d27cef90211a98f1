// A scenario made ready to simulate: its world, the schedule its scheduler
// predicts, and the execution that will replay it. Shared by `run`, `step`
// and the tests.
#pragma once

#include <memory>

#include "scheduling/schedule.hpp"
#include "sim/execution.hpp"
#include "sim/world.hpp"
#include "tools/io/json.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct PreparedRun {
  Scenario scenario;
  World world;
  scheduling::Schedule schedule;         // the prediction
  std::unique_ptr<Execution> execution;  // refers to `world`: keep them together
};

// Throws InputError for bad scenarios (abstract ones included: they have no world).
std::unique_ptr<PreparedRun> prepare_run(Scenario scenario);

// The simulated figures as JSON: the schedule's object (docs/contracts.md) plus
// `simulated_completion`, the error, and per leg the simulated record.
Json run_json(const PreparedRun& run);

// The readable summary of a finished run.
std::string run_summary(const PreparedRun& run);

}  // namespace courier
