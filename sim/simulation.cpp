#include "sim/simulation.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace courier {
namespace {

// Shortest round-trip form, so the message names the exact offending value.
std::string str(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

[[noreturn]] void reject(const char* where, const std::string& why) {
  throw std::invalid_argument(std::string("courier::Simulation::") + where + ": " + why);
}

// Marks the loop as busy for the lifetime of one dispatch, even if the
// handler throws.
class DispatchGuard {
 public:
  explicit DispatchGuard(bool& flag) : flag_(flag) { flag_ = true; }
  ~DispatchGuard() { flag_ = false; }
  DispatchGuard(const DispatchGuard&) = delete;
  DispatchGuard& operator=(const DispatchGuard&) = delete;

 private:
  bool& flag_;
};

}  // namespace

EventId Simulation::schedule_at(Time t, int kind, Handler h) {
  if (!std::isfinite(t)) reject("schedule_at", "time " + str(t) + " is not finite");
  if (t < now_)
    reject("schedule_at", "time " + str(t) + " is in the past (now is " + str(now_) + ")");
  if (!h) reject("schedule_at", "empty handler");
  return queue_.push(t, kind, std::move(h));
}

EventId Simulation::schedule_in(Time delay, int kind, Handler h) {
  if (!std::isfinite(delay)) reject("schedule_in", "delay " + str(delay) + " is not finite");
  if (delay < 0) reject("schedule_in", "delay " + str(delay) + " is negative");
  const Time t = now_ + delay;
  if (!std::isfinite(t)) reject("schedule_in", "time " + str(t) + " is not finite");
  if (!h) reject("schedule_in", "empty handler");
  return queue_.push(t, kind, std::move(h));
}

std::optional<EventKey> Simulation::peek() const {
  if (queue_.empty()) return std::nullopt;
  return queue_.top();
}

std::optional<Time> Simulation::next_time() const {
  if (queue_.empty()) return std::nullopt;
  return queue_.top().time;
}

// The loop: pop, advance the clock, dispatch.
std::optional<EventRecord> Simulation::step() {
  if (dispatching_) throw std::logic_error("courier::Simulation::step: called from a handler");
  if (queue_.empty()) return std::nullopt;
  auto [key, handler] = queue_.pop();
  if (key.time < now_)  // invariant: schedule_at rejects the past, so this is a kernel bug
    throw std::logic_error("courier::Simulation::step: time went backwards");
  now_ = key.time;
  const EventRecord record{++executed_, key.id, key.time, key.kind};
  DispatchGuard guard(dispatching_);
  if (observer_) observer_(record);
  handler(*this);
  return record;
}

void Simulation::run_until(Time t) {
  if (!std::isfinite(t)) reject("run_until", "time " + str(t) + " is not finite");
  if (t < now_)
    reject("run_until", "time " + str(t) + " is in the past (now is " + str(now_) + ")");
  if (dispatching_) throw std::logic_error("courier::Simulation::run_until: called from a handler");
  while (!queue_.empty() && queue_.top().time <= t) step();
  now_ = t;
}

void Simulation::run() {
  if (dispatching_) throw std::logic_error("courier::Simulation::run: called from a handler");
  while (step()) {
  }
}

}  // namespace courier
