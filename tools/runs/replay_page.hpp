// The replay viewer: one self-contained HTML page (style, script and data
// inline; nothing fetched) that replays a run from its trace records
// (trace_record.hpp): the grid, the deliveries in tour order, the robot over
// simulated time with the cells it moved along its plan and by the fallback
// navigator, the current leg's planned path, the processor's slices and the
// legs as a Gantt chart (predicted beside simulated), a time scrubber, play
// and pause at a chosen speed, the per-leg table and the current event. The
// map draws only the cells in view, so big worlds stay smooth. The address
// fragment `#t=SECONDS` opens the page at that time.
//
// `courier run --html` feeds it the records as they are made; `courier view`
// feeds it a trace file's lines: the same records give the same page.
#pragma once

#include <string>

#include "tools/io/json.hpp"

namespace courier {

class ReplayPage {
 public:
  // `header`: a trace's first record. Throws std::invalid_argument saying
  // which field is missing or wrong.
  explicit ReplayPage(const Json& header);

  // The records after the header, in order. Throws std::invalid_argument
  // likewise.
  void add(const Json& record);

  std::string html() const;

 private:
  Json header_;       // without the grid
  std::string grid_;  // packed bits, row-major, least significant first
  Json moves_;        // columns: t, x, y, plan, leg, event
  Json events_;       // every record but moves
  double end_ = 0;    // the time of the last record
  std::uint64_t last_event_ = 0;
};

}  // namespace courier
