// The discrete-event kernel: a simulated clock over an EventQueue of handlers.
//
// Events run in increasing (time, kind, insertion number) — the rule stated
// and tested in sim/event_queue.hpp — so the same calls give the same run,
// byte for byte. The kernel knows nothing of planners, schedulers or grids:
// a handler is any callable taking the Simulation, and `kind` is just a
// priority among events at the same instant (lower runs first).
//
// Contract:
//  - The clock starts at 0 and never goes backwards. It moves only when an
//    event runs (to that event's time) or when run_until(t) ends (to t).
//  - Scheduling before now(), or at a NaN/infinite time, throws
//    std::invalid_argument; nothing is ever silently reordered. Scheduling at
//    now() is allowed: the event runs after every pending event that precedes
//    it in the ordering rule, including from inside a handler.
//  - A cancelled event never runs. An event stops being pending just before
//    its handler runs, so a handler cannot cancel itself.
//  - Handlers may schedule and cancel events, but may not call step(),
//    run_until() or run() (std::logic_error): the loop is not re-entrant.
//  - The observer, if set, sees each event's record just before its handler
//    runs. When unset it costs one branch per event.
//  - If a handler throws, the exception leaves step() with that event counted
//    as executed; the simulation stays consistent and can continue.
//
// Not a singleton: every test, scenario and trial builds its own.
// Model: ns-3's DefaultSimulatorImpl (pop, advance the clock, dispatch, check
// that time did not go backwards) and SimCpp20's object-not-global kernel.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "sim/detail/small_handler.hpp"
#include "sim/event_queue.hpp"

namespace courier {

// One executed event. `number` counts executed events from 1, so after a
// step() the record's number equals executed().
struct EventRecord {
  std::uint64_t number = 0;
  EventId id;
  Time time = 0;
  int kind = 0;
  friend bool operator==(const EventRecord&, const EventRecord&) = default;
};

class Simulation {
 public:
  // Any callable taking Simulation&; move-only, 24 bytes. Captures of up to
  // 16 trivially copyable bytes (`this` and a pointer, say) are stored
  // inline; larger ones are heap-allocated (sim/detail/small_handler.hpp).
  using Handler = detail::SmallHandler<Simulation>;
  using Observer = std::function<void(const EventRecord&)>;

  Simulation() = default;
  Simulation(const Simulation&) = delete;  // handlers are bound to one run
  Simulation& operator=(const Simulation&) = delete;

  Time now() const { return now_; }

  // Throws std::invalid_argument if t is before now(), or not finite, or h is
  // empty. Returns the new event's id (its value is the insertion number).
  EventId schedule_at(Time t, int kind, Handler h);
  // schedule_at(now() + delay, ...); delay must be finite and >= 0.
  EventId schedule_in(Time delay, int kind, Handler h);

  // Returns whether the event was pending; false once it has run or been
  // cancelled, and for ids this simulation never issued.
  bool cancel(EventId id) { return queue_.cancel(id); }
  bool pending(EventId id) const { return queue_.pending(id); }
  std::size_t pending_count() const { return queue_.size(); }

  // The key of the event step() would run next, or nothing when idle.
  std::optional<EventKey> peek() const;
  std::optional<Time> next_time() const;

  // Runs exactly one event and says which; nothing (clock unchanged) when no
  // event is pending.
  std::optional<EventRecord> step();
  // Runs every event with time <= t, including ones scheduled meanwhile,
  // then sets the clock to t. Throws std::invalid_argument if t < now() or t
  // is not finite.
  void run_until(Time t);
  // Runs until no event is pending; the clock then reads the last event's time.
  void run();

  std::uint64_t executed() const { return executed_; }

  // An empty observer removes the current one.
  void set_observer(Observer observer) { observer_ = std::move(observer); }

 private:
  EventQueue<Handler> queue_;
  Observer observer_;
  Time now_ = 0;
  std::uint64_t executed_ = 0;
  bool dispatching_ = false;
};

}  // namespace courier
