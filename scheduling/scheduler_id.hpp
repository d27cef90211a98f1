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

// Registered rows (register_scheduler) are numbered from here.
inline constexpr int kFirstRegisteredId = 1000;
// A row of the sources' table, not one registered at run time.
constexpr bool built_in(SchedulerId id) { return static_cast<int>(id) < kFirstRegisteredId; }

}  // namespace courier::scheduling
