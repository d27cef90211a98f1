// The worked examples of the extension points, registered in one call:
// the "steepest" scheduler (user_scheduler.hpp) and the "weighted-astar"
// path planner (weighted_astar.hpp). The profile example (user_profile.hpp)
// needs no registration: a profile is a value. Idempotent.
#pragma once

namespace courier::examples {

void register_examples();

}  // namespace courier::examples
