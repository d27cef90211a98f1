#include "tools/runs/trace_record.hpp"

#include <filesystem>
#include <type_traits>
#include <variant>

#include "scheduling/scheduler.hpp"
#include "tools/io/record_writer.hpp"
#include "tools/runs/planning.hpp"
#include "tools/scenario/profile_used.hpp"

namespace courier {

Json grid_rows(const Grid& grid) {
  Json rows = Json::array();
  std::string row(static_cast<std::size_t>(grid.width()), '.');
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x)
      row[static_cast<std::size_t>(x)] = grid.blocked({x, y}) ? '@' : '.';
    rows.push_back(row);
  }
  return rows;
}

Json trace_header(const PreparedRun& run) {
  const Scenario& s = run.scenario;
  const World& w = run.world;
  Json deliveries = Json::array();
  for (const Cell& c : w.deliveries) deliveries.push_back(to_json(c));
  Json header{{"format", "courier trace"},
              {"version", 1},
              {"scenario", s.name},
              {"seed", s.seed},
              {"scheduler", std::string(scheduling::traits(run.schedule.scheduler).name)},
              {"profile", to_json(profile_used(s))},
              {"width", w.grid.width()},
              {"height", w.grid.height()},
              {"start", to_json(w.start)},
              {"deliveries", deliveries},
              {"speed", s.speed},
              {"expansion_cost", s.expansion_cost},
              {"exchange_cost", s.exchange_cost},
              {"carry_over", s.carry_over},
              {"plan", schedule_json(run.schedule, run.interval)}};
  // The map's file name only (not its folder), so that a trace reads the
  // same wherever the scenario was run.
  if (s.world && !s.world->map_file.empty())
    header["map"] = std::filesystem::path(s.world->map_file).filename().string();
  header["grid"] = grid_rows(w.grid);
  return header;
}

std::vector<Json> trace_records(const TraceEvent& t) {
  Json event;
  append_fields(event, trace_event_fields(), t);
  std::visit(
      [&event](const auto& payload) {
        using P = std::decay_t<decltype(payload)>;
        if constexpr (std::is_same_v<P, PathSliceEnd>)
          append_fields(event, path_slice_end_fields(), payload);
        else if constexpr (std::is_same_v<P, TourSliceEnd>)
          append_fields(event, tour_slice_end_fields(), payload);
        else if constexpr (std::is_same_v<P, Departure>)
          append_fields(event, departure_fields(), payload);
        else
          append_fields(event, move_fields(), payload);
      },
      t.payload);
  std::vector<Json> records{std::move(event)};
  if (const Arrival* arrival = t.arrival()) {
    // The common fields of the move, as an arrival with its own detail.
    Json record;
    for (const RecordField<TraceEvent>& field : trace_event_fields())
      record[std::string(field.name)] = field.name == "kind" ? Json("arrival")
                                        : field.name == "detail"
                                            ? Json(arrival->detail)
                                            : field_json(field.get(t), field.type);
    append_fields(record, arrival_fields(), *arrival);
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace courier
