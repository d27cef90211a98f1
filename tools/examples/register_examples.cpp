#include "tools/examples/register_examples.hpp"

#include "tools/examples/user_scheduler.hpp"
#include "tools/examples/weighted_astar.hpp"

namespace courier::examples {

void register_examples() {
  register_steepest_scheduler();
  register_weighted_astar_planner();
}

}  // namespace courier::examples
