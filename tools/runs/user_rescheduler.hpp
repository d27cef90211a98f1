// Closed loops written outside the sources. A scheduler registered with
// scheduling::register_scheduler decides up front only; a factory registered
// here for its name makes the Rescheduler of each run from the run's
// resolved scenario, and rescheduler_for (planning.hpp) returns it, so the execution
// calls it at every decision point exactly as it calls pr1-cl's. The Python
// module's `decide=` callbacks are such factories (tools/python).
#pragma once

#include <functional>
#include <string_view>

#include "scheduling/scheduler_id.hpp"
#include "sim/execution.hpp"
#include "tools/runs/resolved_scenario.hpp"

namespace courier {

// Called once per run (from any thread: compare runs trials on several).
using ReschedulerFactory = std::function<Rescheduler(const ResolvedScenario&)>;

// Throws std::invalid_argument unless `scheduler` names a registered row
// (built-in schedulers keep their own closed loops) or for a null factory.
// A name registered again gets the new factory. Thread-safe.
void register_rescheduler(std::string_view scheduler, ReschedulerFactory factory);

// The factory registered for the row `scheduler` (its id), or null.
ReschedulerFactory registered_rescheduler(scheduling::SchedulerId scheduler);

}  // namespace courier
