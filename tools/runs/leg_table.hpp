// The per-leg table of a finished run as CSV (`courier run --csv FILE`):
// one row per leg in tour order, the columns of `run --json`'s
// simulation.legs (docs/contracts.md), cells split into x and y:
//
//   leg,from_x,from_y,to_x,to_y,distance,scheduled_deliberation,
//   realised_deliberation,expansions,path_complete,planned_cells,
//   fallback_cells,predicted_begin,predicted_end,begin,end
//
// Times in simulated seconds, deliberation in processor seconds (scheduled:
// `until complete` where the leg is planned to completion), path_complete 0
// or 1. Numbers in the shortest form that reads back to the same double.
#pragma once

#include <string>

#include "tools/runs/prepared_run.hpp"

namespace courier {

std::string leg_table_csv(const PreparedRun& run);

}  // namespace courier
