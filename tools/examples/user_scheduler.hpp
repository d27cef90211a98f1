// Worked example: a scheduler written outside scheduling/, registered with
// its traits and name, and from then on usable wherever a built-in one is:
// `scheduler:` in scenarios, run/plan/step --scheduler, compare --schedulers
// (with :paper too), and the help texts.
//
// "steepest": every leg gets the deliberation per cell where the profile's
// first (steepest) segment ends, x_1, so each leg buys exactly the travel
// that planning buys most cheaply, and nothing more. It ignores the
// processor/robot overlap Sched-1 optimises, so it is a fair straw man:
// better than no planning where planning pays, worse than pr1.
#pragma once

#include <span>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::examples {

// The schedule: allotments d_i * x_1, placed by scheduling::allotted_schedule.
scheduling::Schedule steepest_schedule(const scheduling::PathProfile& profile,
                                       std::span<const double> legs);

// Registers "steepest" (once; later calls do nothing).
void register_steepest_scheduler();

}  // namespace courier::examples
