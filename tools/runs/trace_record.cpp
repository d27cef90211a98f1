#include "tools/runs/trace_record.hpp"

#include <cmath>

#include "tools/runs/planning.hpp"
#include "tools/scenario/profile_used.hpp"

namespace courier {
namespace {

// A leg's allotment as in run --json: seconds, or "until complete".
Json allotment(double seconds) {
  return std::isinf(seconds) ? Json("until complete") : Json(seconds);
}

Json path_json(const std::vector<Cell>& path) {
  Json cells = Json::array();
  for (const Cell& c : path) cells.push_back(to_json(c));
  return cells;
}

}  // namespace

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
  return {{"format", "courier trace"},
          {"version", 1},
          {"scenario", s.name},
          {"seed", s.seed},
          {"scheduler", run.schedule.scheduler},
          {"profile", to_json(profile_used(s))},
          {"width", w.grid.width()},
          {"height", w.grid.height()},
          {"start", to_json(w.start)},
          {"deliveries", deliveries},
          {"speed", s.speed},
          {"expansion_cost", s.expansion_cost},
          {"exchange_cost", s.exchange_cost},
          {"carry_over", s.carry_over},
          {"plan", schedule_json(run.schedule)},
          {"grid", grid_rows(w.grid)}};
}

Json trace_event(const TraceEntry& t) {
  Json j{{"event", t.number}, {"time", t.time},           {"kind", to_string(t.kind)},
         {"leg", t.leg},      {"robot", to_json(t.cell)}, {"detail", t.detail}};
  switch (t.kind) {
    case EventKind::slice_end:
      j["slice"] = t.tour_improvement ? "tour" : "path";
      j["start"] = t.slice_start;
      j["used"] = t.used;
      if (t.tour_improvement) {
        j["exchanges"] = t.exchanges;
      } else {
        j["scheduled"] = allotment(t.scheduled_allotment);
        j["allotted"] = allotment(t.realised_allotment);
        j["expansions"] = t.expansions;
        j["path_complete"] = t.path_complete;
      }
      break;
    case EventKind::depart:
      j["path_cells"] = t.path_cells;
      break;
    case EventKind::move:
      j["along_plan"] = t.along_plan;
      break;
  }
  // Closed loop: a decision was taken here; the completion predicted from here.
  if (t.decision) j["predicted_completion"] = t.predicted_completion;
  return j;
}

std::vector<Json> trace_records(const TraceEntry& t, const Execution& execution) {
  std::vector<Json> records{trace_event(t)};
  const auto& legs = execution.legs();
  const bool has_leg = t.leg >= 1 && static_cast<std::size_t>(t.leg) <= legs.size();
  if (t.kind == EventKind::depart && has_leg) {
    const LegRecord& leg = legs[static_cast<std::size_t>(t.leg - 1)];
    Json& depart = records.front();
    depart["to"] = to_json(leg.to);
    depart["distance"] = leg.distance;
    depart["predicted_begin"] = leg.predicted_begin;
    depart["predicted_end"] = leg.predicted_end;
    depart["path"] = path_json(execution.planned_path());
  }
  if (t.kind == EventKind::move && t.arrival && has_leg) {
    const LegRecord& leg = legs[static_cast<std::size_t>(t.leg - 1)];
    records.push_back({{"event", t.number},
                       {"time", t.time},
                       {"kind", "arrival"},
                       {"leg", t.leg},
                       {"robot", to_json(t.cell)},
                       {"detail", "leg " + std::to_string(t.leg) + " delivered: " +
                                      std::to_string(leg.planned_cells) + " planned and " +
                                      std::to_string(leg.fallback_cells) + " fallback cells"},
                       {"begin", leg.begin},
                       {"planned_cells", leg.planned_cells},
                       {"fallback_cells", leg.fallback_cells},
                       {"predicted_end", leg.predicted_end}});
  }
  return records;
}

}  // namespace courier
