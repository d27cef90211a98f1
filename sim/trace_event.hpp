// TraceEvent: one executed kernel event, for traces, the stepper and the
// debugger, typed by kind: each kind's payload holds only what that kind
// knows, so no reader can take a field that belongs to another kind.
//
//   PathSliceEnd   a slice of one leg's path planning ended
//   TourSliceEnd   tour improvement ended (it belongs to no leg: leg 0)
//   Departure      the robot left on a leg, with the path it will follow
//   Move           the robot moved one cell; the move onto the leg's
//                  delivery carries the leg's Arrival
//
// Every type has its field table (sim/record_field.hpp): the `--trace`
// writer (tools/runs/trace_record.hpp), Python's trace columns and the
// stepper walk them, and tests/runs/record_fields_test.cpp holds them
// against docs/schemas/trace.schema.json and the replay page. A field added
// to a payload and its table appears in all of them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/event_kind.hpp"
#include "sim/grid.hpp"
#include "sim/record_field.hpp"

namespace courier {

struct PathSliceEnd {
  double start = 0;              // when the slice began
  double used = 0;               // processor seconds it took
  double scheduled = 0;          // the leg's allotment (kUntilComplete: until complete)
  double allotted = 0;           // what the processor gave it
  std::uint64_t expansions = 0;  // A* expansions
  bool path_complete = false;    // its path is complete
  std::optional<double> predicted_completion;  // closed loop: the decision taken here
};

struct TourSliceEnd {
  double start = 0;
  double used = 0;
  std::uint64_t exchanges = 0;  // 2-opt exchanges made
  std::optional<double> predicted_completion;
};

struct Departure {
  int path_cells = 0;  // moves along the planned path
  Cell to;             // the leg's delivery
  int distance = 0;    // Manhattan distance to it
  double predicted_begin = 0, predicted_end = 0;
  std::vector<Cell> path;  // the planned path from the robot's cell (path_cells + 1 cells)
};

// The leg a move ended, as the trace's `arrival` record shows it.
struct Arrival {
  std::string detail;
  double begin = 0;  // when the leg was departed on
  int planned_cells = 0;
  int fallback_cells = 0;
  double predicted_end = 0;
};

struct Move {
  bool along_plan = false;  // along the planned path (else the fallback navigator)
  std::optional<double> predicted_completion;
  std::optional<Arrival> arrival;  // it reached the leg's delivery, which ends the leg
};

using TracePayload = std::variant<PathSliceEnd, TourSliceEnd, Departure, Move>;

struct TraceEvent {
  std::uint64_t number = 0;  // the kernel event, from 1
  double time = 0;
  // The event's leg (1-based): the leg planned, departed on or travelled;
  // 0 for the end of tour improvement.
  int leg = 0;
  Cell cell;           // robot position after the event
  std::string detail;  // for people; code reads the payload
  TracePayload payload;

  EventKind kind() const;
  // A closed-loop decision taken at this event: the completion it predicts.
  std::optional<double> predicted_completion() const;
  const Arrival* arrival() const;  // the leg this move ended, or null
};

// event, time, kind, leg, robot, detail: every record's first fields.
FieldTable<TraceEvent> trace_event_fields();

// Each payload's own, in the order they follow the common ones. (Here, not
// in a .cpp: a field is added to its struct and its table in this file.)
namespace detail {
inline FieldValue optional_value(const std::optional<double>& x) {
  return x ? FieldValue(*x) : FieldValue();
}
}  // namespace detail

inline FieldTable<PathSliceEnd> path_slice_end_fields() {
  using F = RecordField<PathSliceEnd>;
  using P = const PathSliceEnd&;
  static constexpr std::array kFields{
      F{"slice", FieldType::text, [](P) -> FieldValue { return std::string("path"); }},
      F{"start", FieldType::number, [](P p) -> FieldValue { return p.start; }},
      F{"used", FieldType::number, [](P p) -> FieldValue { return p.used; }},
      F{"scheduled", FieldType::allotment, [](P p) -> FieldValue { return p.scheduled; }},
      F{"allotted", FieldType::allotment, [](P p) -> FieldValue { return p.allotted; }},
      F{"expansions", FieldType::count, [](P p) -> FieldValue { return p.expansions; }},
      F{"path_complete", FieldType::flag, [](P p) -> FieldValue { return p.path_complete; }},
      F{"predicted_completion", FieldType::number,
        [](P p) { return detail::optional_value(p.predicted_completion); }},
  };
  return kFields;
}

inline FieldTable<TourSliceEnd> tour_slice_end_fields() {
  using F = RecordField<TourSliceEnd>;
  using T = const TourSliceEnd&;
  static constexpr std::array kFields{
      F{"slice", FieldType::text, [](T) -> FieldValue { return std::string("tour"); }},
      F{"start", FieldType::number, [](T t) -> FieldValue { return t.start; }},
      F{"used", FieldType::number, [](T t) -> FieldValue { return t.used; }},
      F{"exchanges", FieldType::count, [](T t) -> FieldValue { return t.exchanges; }},
      F{"predicted_completion", FieldType::number,
        [](T t) { return detail::optional_value(t.predicted_completion); }},
  };
  return kFields;
}

inline FieldTable<Departure> departure_fields() {
  using F = RecordField<Departure>;
  using D = const Departure&;
  static constexpr std::array kFields{
      F{"path_cells", FieldType::integer, [](D d) -> FieldValue { return d.path_cells; }},
      F{"to", FieldType::cell, [](D d) -> FieldValue { return d.to; }},
      F{"distance", FieldType::integer, [](D d) -> FieldValue { return d.distance; }},
      F{"predicted_begin", FieldType::number, [](D d) -> FieldValue { return d.predicted_begin; }},
      F{"predicted_end", FieldType::number, [](D d) -> FieldValue { return d.predicted_end; }},
      F{"path", FieldType::path, [](D d) -> FieldValue { return d.path; }},
  };
  return kFields;
}

inline FieldTable<Move> move_fields() {
  using F = RecordField<Move>;
  using M = const Move&;
  static constexpr std::array kFields{
      F{"along_plan", FieldType::flag, [](M m) -> FieldValue { return m.along_plan; }},
      F{"predicted_completion", FieldType::number,
        [](M m) { return detail::optional_value(m.predicted_completion); }},
  };
  return kFields;
}

inline FieldTable<Arrival> arrival_fields() {
  using F = RecordField<Arrival>;
  using A = const Arrival&;
  static constexpr std::array kFields{
      F{"begin", FieldType::number, [](A a) -> FieldValue { return a.begin; }},
      F{"planned_cells", FieldType::integer, [](A a) -> FieldValue { return a.planned_cells; }},
      F{"fallback_cells", FieldType::integer, [](A a) -> FieldValue { return a.fallback_cells; }},
      F{"predicted_end", FieldType::number, [](A a) -> FieldValue { return a.predicted_end; }},
  };
  return kFields;
}

}  // namespace courier
