// LegRecord: everything measured about one leg of a run, and its field
// table (what `run --json` prints per leg as simulation.legs, Python's leg
// columns and the run schema's leg properties; sim/record_field.hpp).
//
// "Realised" deliberation is the processor time a leg's planning really
// took (deliberation_end - deliberation_start, JSON realised_deliberation);
// `allotted` is what the processor granted it, which work conservation or
// carry-over may make differ from the schedule's (trace `allotted`).
#pragma once

#include <cstdint>
#include <optional>

#include "sim/grid.hpp"
#include "sim/record_field.hpp"

namespace courier {

struct LegRecord {
  Cell from, to;
  int distance = 0;                // d: Manhattan, or the landmark bound on maps
  double scheduled_allotment = 0;  // what the plan gave
  double allotted = 0;             // what the processor could give (work-conserving)
  double deliberation_start = 0, deliberation_end = 0;
  std::uint64_t expansions = 0;
  double monitoring = 0;  // processor seconds spent at monitoring points (in the slice)
  bool path_complete = false;
  int planned_cells = 0;   // moves along the planned prefix
  int fallback_cells = 0;  // moves by the navigator
  double predicted_begin = 0, predicted_end = 0;
  double begin = 0, end = 0;  // simulated
  bool started = false, finished = false;
  // Closed loop: the completion the decision at this leg's arrival predicted.
  std::optional<double> completion_predicted_at_end;

  // Processor seconds its path planning took (the realised deliberation).
  double realised_deliberation() const { return deliberation_end - deliberation_start; }
};

// from, to, distance, scheduled_deliberation, realised_deliberation,
// expansions, path_complete, planned_cells, fallback_cells, predicted_begin,
// predicted_end, begin, end.
FieldTable<LegRecord> leg_record_fields();

}  // namespace courier
