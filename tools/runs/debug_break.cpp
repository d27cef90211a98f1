#include "tools/runs/debug_break.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <utility>

extern "C" __attribute__((noinline, used)) void courier_debug_break(
    std::uint64_t event, double time, const courier::DebugContext* context) {
  // Keeps the call and its arguments alive (in registers gdb can read) in
  // optimised builds; emits no instruction.
  asm volatile("" : : "g"(event), "g"(time), "g"(context) : "memory");
}

namespace courier {
namespace {

// Shortest round-trip form (fmt's default for doubles).
std::string str(double x) { return fmt::format("{}", x); }

// CLI11's own range checks print doubles in full; these say what is expected.
std::string check_event(const std::string& text) {
  std::uint64_t n = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (r.ec != std::errc{} || r.ptr != text.data() + text.size() || n == 0)
    return "expected an event number >= 1, got " + text;
  return {};
}

std::string check_time(const std::string& text) {
  double t = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), t);
  if (r.ec != std::errc{} || r.ptr != text.data() + text.size() || !std::isfinite(t) || t < 0)
    return "expected a finite time >= 0, got " + text;
  return {};
}

}  // namespace

void add_debug_break_options(CLI::App& command, DebugBreakAt& at) {
  command
      .add_option("--break-at-event", at.event,
                  "Call courier_debug_break right after event N (numbered from 1, as in --trace); "
                  "stop here in gdb: break courier_debug_break (tools/gdb/README.md)")
      ->check(CLI::Validator(check_event, ""))
      ->type_name("N");
  command
      .add_option("--break-at-time", at.time,
                  "Call courier_debug_break right after the first event at simulated time >= T; "
                  "stop here in gdb: break courier_debug_break (tools/gdb/README.md)")
      ->check(CLI::Validator(check_time, ""))
      ->type_name("T");
}

DebugBreak::DebugBreak(DebugBreakAt at, const Execution& execution,
                       const scheduling::Schedule* schedule)
    : at_(at), execution_(&execution), schedule_(schedule) {}

TraceSink DebugBreak::wrap(TraceSink sink) {
  return [this, sink = std::move(sink)](const TraceEvent& entry) {
    if (sink) sink(entry);
    on_event(entry);
  };
}

void DebugBreak::on_event(const TraceEvent& entry) {
  ++events_seen_;
  last_time_ = entry.time;
  const bool at_event = at_.event && !event_reached_ && entry.number == *at_.event;
  const bool at_time = at_.time && !time_reached_ && entry.time >= *at_.time;
  event_reached_ = event_reached_ || at_event;
  time_reached_ = time_reached_ || at_time;
  if (!at_event && !at_time) return;
  const DebugContext context{&entry, execution_, schedule_, execution_->simulation().peek()};
  courier_debug_break(entry.number, entry.time, &context);
}

std::string DebugBreak::unreached() const {
  std::string out;
  const auto add = [&out](const std::string& what) { out += (out.empty() ? "" : ", ") + what; };
  const std::string had = " (the run had " + std::to_string(events_seen_) +
                          " events, the last at t=" + str(last_time_) + ")";
  if (at_.event && !event_reached_) add("--break-at-event " + std::to_string(*at_.event) + had);
  if (at_.time && !time_reached_) add("--break-at-time " + str(*at_.time) + had);
  return out;
}

}  // namespace courier
