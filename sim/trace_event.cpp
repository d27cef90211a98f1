#include "sim/trace_event.hpp"

#include <array>

namespace courier {
const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::slice_end:
      return "slice_end";
    case EventKind::depart:
      return "depart";
    case EventKind::move:
      return "move";
  }
  return "?";
}

EventKind TraceEvent::kind() const {
  return std::holds_alternative<Departure>(payload) ? EventKind::depart
         : std::holds_alternative<Move>(payload)    ? EventKind::move
                                                    : EventKind::slice_end;
}

std::optional<double> TraceEvent::predicted_completion() const {
  return std::visit(
      [](const auto& p) -> std::optional<double> {
        if constexpr (requires { p.predicted_completion; }) return p.predicted_completion;
        return std::nullopt;
      },
      payload);
}

const Arrival* TraceEvent::arrival() const {
  const Move* move = std::get_if<Move>(&payload);
  return move != nullptr && move->arrival ? &*move->arrival : nullptr;
}

FieldTable<TraceEvent> trace_event_fields() {
  using F = RecordField<TraceEvent>;
  using E = const TraceEvent&;
  static constexpr std::array kFields{
      F{"event", FieldType::count, [](E e) -> FieldValue { return e.number; }},
      F{"time", FieldType::number, [](E e) -> FieldValue { return e.time; }},
      F{"kind", FieldType::text,
        [](E e) -> FieldValue { return std::string(to_string(e.kind())); }},
      F{"leg", FieldType::integer, [](E e) -> FieldValue { return e.leg; }},
      F{"robot", FieldType::cell, [](E e) -> FieldValue { return e.cell; }},
      F{"detail", FieldType::text, [](E e) -> FieldValue { return e.detail; }},
  };
  return kFields;
}

}  // namespace courier
