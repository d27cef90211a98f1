// The records of a `--trace` file (docs/contracts.md; the schema is
// docs/schemas/trace.schema.json): one JSON object a line, a header first,
// then one record per kernel event, every value in a field of its own.
//
//   header    what the run is: scenario, seed, scheduler, the world (size,
//             start, deliveries, the grid as rows of '.' free and '@'
//             blocked), the costs and the plan the scheduler predicted, so
//             that a trace can be replayed (`courier view`) without its
//             scenario file.
//   events    slice_end (a slice of path planning or tour improvement ended),
//             depart, move; a move that reaches its leg's delivery is
//             followed by an `arrival` record with the same event number
//             (the arrival is part of that kernel event). Each record is its
//             event's fields (sim/trace_event.hpp's tables): the common ones,
//             then its kind's.
#pragma once

#include <string>
#include <vector>

#include "sim/trace_event.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/prepared_run.hpp"

namespace courier {

// The first line: the run before its first event.
Json trace_header(const PreparedRun& run);

// Every record of one event: the event's own, then the arrival record when
// the event ended a leg.
std::vector<Json> trace_records(const TraceEvent& event);

// The world as the header's grid rows: '.' free, '@' blocked.
Json grid_rows(const Grid& grid);

}  // namespace courier
