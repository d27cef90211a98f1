// ProcessorState: what the one simulated processor of an Execution is doing,
// as one value: idle, improving the tour, or running a slice of one leg's
// path planning. Each state holds what only it has (the search under way,
// the pending end event), so no flag can disagree with another.
#pragma once

#include <memory>
#include <variant>

#include "sim/event_queue.hpp"
#include "sim/path_planner.hpp"

namespace courier {

struct ProcessorIdle {};

struct ProcessorImproving {
  double start = 0;  // when tour improvement began
  EventId end{};     // its scheduled end (moved when a closed loop cuts it short)
};

struct ProcessorSlicing {
  int leg = 0;  // 0-based
  std::unique_ptr<PathSearch> search;
  EventId end{};  // the slice's end event (rescheduled when a decision resizes it)
  // The slice ends at its event: a monitoring point chose to stop.
  bool stopping = false;
};

using ProcessorState = std::variant<ProcessorIdle, ProcessorImproving, ProcessorSlicing>;

}  // namespace courier
