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
// One story per prediction: the Gantt chart's predicted rows and the leg
// table's predicted columns show the same schedule, named on both: the
// header's plan (up front) or, where tour improvement re-planned the legs
// (the departures' predictions differ from the plan's: pr2, pr3), Sched-1's
// on the improved tour, with the up-front legs in a row of their own. The
// 90% interval (the plan's `prediction_interval`, when the trace has it) is a
// band on the up-front row; a closed loop's decisions (records carrying
// `predicted_completion`) are marked on the processor's row.
//
// `courier run --html` feeds it the records as they are made; `courier view`
// feeds it a trace file's lines: the same records give the same page.
// `replay_html` puts several runs on one page (`courier view A.jsonl
// B.jsonl`): one clock and one time axis, maps side by side, Gantt charts
// stacked, so that two schedulers on the same seed can be watched together.
#pragma once

#include <span>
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

  // The page of this run alone: replay_html({this}).
  std::string html() const;

  // What the page's script reads of this run (its slot in the page's data).
  Json data() const;

 private:
  Json header_;       // without the grid
  std::string grid_;  // packed bits, row-major, least significant first
  Json moves_;        // columns: t, x, y, plan, leg, event
  Json events_;       // every record but moves
  Json decisions_;    // a closed loop's: [{time, predicted}] (from any record)
  double end_ = 0;    // the time of the last record
  std::uint64_t last_event_ = 0;
};

// One page for several runs, in the order given (at least one).
std::string replay_html(std::span<const ReplayPage* const> runs);

}  // namespace courier
