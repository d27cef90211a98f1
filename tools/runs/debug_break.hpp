// Stopping in a debugger at a chosen event: `courier run SCENARIO
// --break-at-event N` (or `--break-at-time T`) calls courier_debug_break once,
// right after that event has run, with the state at hand. Under gdb,
// `break courier_debug_break` stops there (tools/gdb/courier.gdb sets it and
// loads the pretty-printers; tools/gdb/README.md has the recipe).
//
// Why a function and not a conditional breakpoint: a condition on the event
// number would be evaluated by gdb at every event (slow, and needs the
// debugger to see through inlining); one call of an extern "C" function that
// is never inlined or removed gives a stable symbol to break on in any build.
//
// The hook is the execution's trace sink (Execution::set_trace runs it after
// every event), composed with any sink already requested (--trace): the sink
// runs first, so the trace file has the line of the event gdb stops at.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "scheduling/schedule.hpp"
#include "sim/event_queue.hpp"
#include "sim/execution.hpp"
#include "sim/trace_event.hpp"

namespace courier {

// What gdb sees at the stop: `p *context`, `p *context->execution`, ...
struct DebugContext {
  const TraceEvent* entry = nullptr;               // the event that just ran
  const Execution* execution = nullptr;            // robot, legs, kernel (sim_)
  const scheduling::Schedule* schedule = nullptr;  // the prediction, if known
  std::optional<EventKey> next;                    // the next pending event, if any
};

struct DebugBreakAt {
  std::optional<std::uint64_t> event;  // event number, from 1 (TraceEvent::number)
  std::optional<double> time;          // the first event at a simulated time >= this
  bool any() const { return event.has_value() || time.has_value(); }
};

// Adds --break-at-event N and --break-at-time T to a subcommand (run, step).
void add_debug_break_options(CLI::App& command, DebugBreakAt& at);

using TraceSink = std::function<void(const TraceEvent&)>;

class DebugBreak {
 public:
  // `execution` and `schedule` (may be null) must outlive this object.
  DebugBreak(DebugBreakAt at, const Execution& execution,
             const scheduling::Schedule* schedule = nullptr);
  DebugBreak(const DebugBreak&) = delete;
  DebugBreak& operator=(const DebugBreak&) = delete;

  // A sink that runs `sink` (may be empty), then calls courier_debug_break
  // for the first event matching each requested condition. Refers to *this.
  TraceSink wrap(TraceSink sink);

  // The requested conditions no event met, e.g. "--break-at-event 900 (the
  // run had 312 events)"; empty when every one was met.
  std::string unreached() const;

 private:
  void on_event(const TraceEvent& entry);

  DebugBreakAt at_;
  const Execution* execution_;
  const scheduling::Schedule* schedule_;
  bool event_reached_ = false;
  bool time_reached_ = false;
  std::uint64_t events_seen_ = 0;
  double last_time_ = 0;
};

}  // namespace courier

// Does nothing, and is never inlined or optimised away: a place to stop.
// `event` and `time` are the stopping event's number and simulated time.
extern "C" void courier_debug_break(std::uint64_t event, double time,
                                    const courier::DebugContext* context);
