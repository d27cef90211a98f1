// EventKind: the kernel events an Execution schedules (sim/execution.hpp),
// in their order among events at the same instant: a slice that ends at the
// instant the robot arrives lets it depart at once.
#pragma once

namespace courier {

enum class EventKind : int { slice_end = 0, depart = 1, move = 2 };
const char* to_string(EventKind kind);

}  // namespace courier
