// SchedulerId: which row of the scheduler table (scheduling/scheduler.hpp)
// a schedule came from. A Schedule carries it instead of a name, so nothing
// downstream looks a name up again; traits(id) gives the row, and its name
// is what JSON and text print.
#pragma once

namespace courier::scheduling {

// The built-in rows; a registered scheduler gets a fresh id past them.
enum class SchedulerId : int {
  none,
  plan_first,
  greedy,
  pr1,
  pr2,
  pr3,
  pr1_cl,
  pr2_cl,
  pr3_cl,
  pr1_dp,
  pr1_voc
};

}  // namespace courier::scheduling
