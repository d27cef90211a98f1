#include "tools/runs/leg_table.hpp"

#include <fmt/format.h>

#include <cmath>

namespace courier {

std::string leg_table_csv(const PreparedRun& run) {
  std::string out =
      "leg,from_x,from_y,to_x,to_y,distance,scheduled_deliberation,realised_deliberation,"
      "expansions,path_complete,planned_cells,fallback_cells,predicted_begin,predicted_end,begin,"
      "end\n";
  int i = 1;
  for (const LegRecord& leg : run.execution->legs()) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", i++, leg.from.x,
                       leg.from.y, leg.to.x, leg.to.y, leg.distance,
                       std::isinf(leg.scheduled_allotment)
                           ? std::string("until complete")
                           : fmt::format("{}", leg.scheduled_allotment),
                       leg.deliberation_end - leg.deliberation_start, leg.expansions,
                       leg.path_complete ? 1 : 0, leg.planned_cells, leg.fallback_cells,
                       leg.predicted_begin, leg.predicted_end, leg.begin, leg.end);
  }
  return out;
}

}  // namespace courier
