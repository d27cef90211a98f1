// The kernel's contract: one event per step, a clock that never goes back,
// cancellation, handlers that schedule and cancel, run_until, errors for the
// past, and byte-for-byte determinism of the observed trace.
#include "sim/simulation.hpp"

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

namespace {

using courier::EventId;
using courier::EventRecord;
using courier::Simulation;
using courier::Time;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool sanitized() {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s != nullptr && s[0] == '1';
}

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

// Appends each handler's label to a log, so tests can say what ran in what order.
struct Log {
  std::vector<std::string> entries;
  Simulation::Handler add(std::string label) {
    return [this, label](Simulation&) { entries.push_back(label); };
  }
};

// A random workload whose handlers spawn children (zero delays included, so
// equal times are common), cancel earlier events, and log what they see.
// Returns the observer's trace, one line per executed event.
std::string random_run(std::uint64_t seed, int roots, std::vector<Time>* times = nullptr) {
  Simulation sim;
  std::mt19937_64 rng(seed);
  std::vector<EventId> ids;
  std::ostringstream trace;
  trace.precision(17);
  sim.set_observer([&](const EventRecord& r) {
    trace << r.number << ' ' << r.id.value << ' ' << r.time << ' ' << r.kind << '\n';
    if (times != nullptr) times->push_back(r.time);
  });
  std::function<void(Simulation&)> spawn = [&](Simulation& s) {
    const auto r = rng() % 8;
    if (r < 3) {
      const Time delay = r == 0 ? 0.0 : static_cast<double>(rng() % 4) * 0.5;
      ids.push_back(s.schedule_in(delay, static_cast<int>(rng() % 3), spawn));
    }
    if (r == 3 && !ids.empty()) {
      const bool cancelled = s.cancel(ids[rng() % ids.size()]);
      trace << "cancel " << cancelled << '\n';
    }
  };
  for (int i = 0; i < roots; ++i)
    ids.push_back(
        sim.schedule_at(static_cast<double>(rng() % 16), static_cast<int>(rng() % 3), spawn));
  sim.run();
  trace << "end " << sim.now() << ' ' << sim.executed() << '\n';
  return trace.str();
}

}  // namespace

TEST_CASE("equal-time events run by kind, then in insertion order") {
  Simulation sim;
  Log log;
  sim.schedule_at(1.0, 2, log.add("t1 k2 first"));
  sim.schedule_at(1.0, 0, log.add("t1 k0 first"));
  sim.schedule_at(0.5, 7, log.add("t0.5 k7"));
  sim.schedule_at(1.0, 2, log.add("t1 k2 second"));
  sim.schedule_at(1.0, 0, log.add("t1 k0 second"));
  sim.schedule_at(1.0, -1, log.add("t1 k-1"));
  sim.run();
  CHECK(log.entries == std::vector<std::string>{"t0.5 k7", "t1 k-1", "t1 k0 first", "t1 k0 second",
                                                "t1 k2 first", "t1 k2 second"});
}

TEST_CASE("step runs exactly one event and says which") {
  Simulation sim;
  Log log;
  const EventId a = sim.schedule_at(2.0, 1, log.add("a"));
  const EventId b = sim.schedule_at(1.0, 3, log.add("b"));
  const auto first = sim.step();
  REQUIRE(first.has_value());
  CHECK(*first == EventRecord{1, b, 1.0, 3});
  CHECK(log.entries == std::vector<std::string>{"b"});
  CHECK(sim.now() == 1.0);
  CHECK(sim.executed() == 1);
  CHECK(sim.pending_count() == 1);
  const auto second = sim.step();
  REQUIRE(second.has_value());
  CHECK(*second == EventRecord{2, a, 2.0, 1});
  CHECK(sim.executed() == 2);
}

TEST_CASE("step on an empty simulation returns nothing and leaves the clock alone") {
  Simulation sim;
  CHECK_FALSE(sim.step().has_value());
  CHECK_FALSE(sim.next_time().has_value());
  CHECK_FALSE(sim.peek().has_value());
  sim.run_until(4.0);
  CHECK_FALSE(sim.step().has_value());
  CHECK(sim.now() == 4.0);
  CHECK(sim.executed() == 0);
}

TEST_CASE("next_time and peek show the event step would run") {
  Simulation sim;
  sim.schedule_at(3.0, 0, [](Simulation&) {});
  const EventId soon = sim.schedule_at(2.0, 4, [](Simulation&) {});
  CHECK(sim.next_time() == 2.0);
  REQUIRE(sim.peek().has_value());
  CHECK(sim.peek()->id == soon);
  CHECK(sim.peek()->kind == 4);
  CHECK(sim.cancel(soon));
  CHECK(sim.next_time() == 3.0);
  CHECK(sim.step()->time == 3.0);
}

TEST_CASE("a cancelled event never fires") {
  Simulation sim;
  Log log;
  sim.schedule_at(1.0, 0, log.add("keep 1"));
  const EventId gone = sim.schedule_at(2.0, 0, log.add("cancelled"));
  sim.schedule_at(3.0, 0, log.add("keep 3"));
  CHECK(sim.pending(gone));
  CHECK(sim.cancel(gone));
  CHECK_FALSE(sim.pending(gone));
  CHECK(sim.pending_count() == 2);
  sim.run();
  CHECK(log.entries == std::vector<std::string>{"keep 1", "keep 3"});
  CHECK(sim.executed() == 2);
}

TEST_CASE("cancel of a fired, a cancelled or an unknown event returns false") {
  Simulation sim;
  const EventId fired = sim.schedule_at(1.0, 0, [](Simulation&) {});
  const EventId later = sim.schedule_at(2.0, 0, [](Simulation&) {});
  sim.step();
  CHECK_FALSE(sim.cancel(fired));
  CHECK(sim.cancel(later));
  CHECK_FALSE(sim.cancel(later));
  CHECK_FALSE(sim.cancel(EventId{999, 0}));
  CHECK(sim.pending_count() == 0);
}

TEST_CASE("handlers can schedule events, including at the current time") {
  Simulation sim;
  Log log;
  sim.schedule_at(1.0, 5, log.add("pending k5"));
  sim.schedule_at(1.0, 0, [&](Simulation& s) {
    log.entries.push_back("parent");
    s.schedule_in(0.0, 1, log.add("child k1 at now"));  // before "pending k5": kind 1 < 5
    s.schedule_in(0.0, 5, log.add("child k5 at now"));  // after it: same kind, inserted later
    s.schedule_in(0.5, 0, log.add("child later"));
  });
  sim.run();
  CHECK(log.entries == std::vector<std::string>{"parent", "child k1 at now", "pending k5",
                                                "child k5 at now", "child later"});
  CHECK(sim.now() == 1.5);
}

TEST_CASE("handlers can cancel pending events but not themselves") {
  Simulation sim;
  Log log;
  EventId victim;
  EventId self;
  bool self_cancel = true;
  bool self_pending = true;
  self = sim.schedule_at(1.0, 0, [&](Simulation& s) {
    self_pending = s.pending(self);
    self_cancel = s.cancel(self);
    CHECK(s.cancel(victim));
  });
  victim = sim.schedule_at(1.0, 0, log.add("victim"));
  sim.schedule_at(2.0, 0, log.add("survivor"));
  sim.run();
  CHECK_FALSE(self_pending);
  CHECK_FALSE(self_cancel);
  CHECK(log.entries == std::vector<std::string>{"survivor"});
}

TEST_CASE("scheduling in the past throws and leaves the simulation unchanged") {
  Simulation sim;
  sim.schedule_at(5.0, 0, [](Simulation&) {});
  sim.run();
  REQUIRE(sim.now() == 5.0);
  CHECK_THROWS_AS(sim.schedule_at(4.999, 0, [](Simulation&) {}), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_in(-0.001, 0, [](Simulation&) {}), std::invalid_argument);
  CHECK_THROWS_WITH_AS(sim.schedule_at(1.0, 0, [](Simulation&) {}),
                       doctest::Contains("in the past (now is 5)"), std::invalid_argument);
  CHECK(sim.pending_count() == 0);
  CHECK_NOTHROW(sim.schedule_at(5.0, 0, [](Simulation&) {}));  // now itself is fine
}

TEST_CASE("a handler scheduling in the past gets an exception, and the run can go on") {
  Simulation sim;
  Log log;
  sim.schedule_at(2.0, 0, [](Simulation& s) { s.schedule_at(1.0, 0, [](Simulation&) {}); });
  sim.schedule_at(3.0, 0, log.add("after"));
  CHECK_THROWS_AS(sim.step(), std::invalid_argument);
  CHECK(sim.executed() == 1);
  CHECK(sim.now() == 2.0);
  sim.run();
  CHECK(log.entries == std::vector<std::string>{"after"});
}

TEST_CASE("NaN and infinite times and delays are rejected") {
  Simulation sim;
  const auto noop = [](Simulation&) {};
  CHECK_THROWS_AS(sim.schedule_at(kNaN, 0, noop), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_at(kInf, 0, noop), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_in(kNaN, 0, noop), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_in(kInf, 0, noop), std::invalid_argument);
  constexpr double kMax = std::numeric_limits<double>::max();
  sim.schedule_at(kMax, 0, noop);  // finite, so allowed
  sim.step();
  CHECK(sim.now() == kMax);
  CHECK_THROWS_WITH_AS(sim.schedule_in(kMax, 0, noop), doctest::Contains("not finite"),
                       std::invalid_argument);  // now + delay overflows
  CHECK_THROWS_AS(sim.run_until(kNaN), std::invalid_argument);
  CHECK_THROWS_AS(sim.run_until(kInf), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_at(2.0, 0, Simulation::Handler{}), std::invalid_argument);
  CHECK(sim.pending_count() == 0);
}

TEST_CASE("run_until runs events at or before t, then the clock reads t") {
  Simulation sim;
  Log log;
  sim.schedule_at(1.0, 0, log.add("1"));
  sim.schedule_at(2.0, 0, [&](Simulation& s) {
    log.entries.push_back("2");
    s.schedule_in(0.5, 0, log.add("2.5 from a handler"));
    s.schedule_in(1.5, 0, log.add("3.5 from a handler"));
  });
  sim.schedule_at(3.0, 9, log.add("3 exactly"));
  sim.schedule_at(3.0000001, 0, log.add("just after 3"));
  sim.run_until(3.0);
  CHECK(log.entries == std::vector<std::string>{"1", "2", "2.5 from a handler", "3 exactly"});
  CHECK(sim.now() == 3.0);
  CHECK(sim.pending_count() == 2);
  CHECK(sim.next_time() == 3.0000001);
  sim.run_until(3.0);  // nothing more at 3
  CHECK(sim.executed() == 4);
  CHECK_THROWS_AS(sim.run_until(2.0), std::invalid_argument);
  sim.run_until(10.0);
  CHECK(sim.now() == 10.0);
  CHECK(log.entries.size() == 6);
  CHECK_THROWS_AS(sim.schedule_at(9.0, 0, [](Simulation&) {}), std::invalid_argument);
}

TEST_CASE("run drains the queue and stops the clock at the last event") {
  Simulation sim;
  int count = 0;
  for (int i = 0; i < 10; ++i) sim.schedule_at(i * 0.5, 0, [&](Simulation&) { ++count; });
  sim.run();
  CHECK(count == 10);
  CHECK(sim.now() == 4.5);
  CHECK(sim.pending_count() == 0);
  CHECK(sim.executed() == 10);
}

TEST_CASE("the loop is not re-entrant: step, run and run_until from a handler throw") {
  Simulation sim;
  int thrown = 0;
  sim.schedule_at(1.0, 0, [&](Simulation& s) {
    try {
      s.step();
    } catch (const std::logic_error&) {
      ++thrown;
    }
    try {
      s.run();
    } catch (const std::logic_error&) {
      ++thrown;
    }
    try {
      s.run_until(2.0);
    } catch (const std::logic_error&) {
      ++thrown;
    }
  });
  sim.schedule_at(1.5, 0, [](Simulation&) {});
  sim.step();
  CHECK(thrown == 3);
  CHECK(sim.executed() == 1);
  CHECK(sim.pending_count() == 1);
}

TEST_CASE("the observer sees every executed event, numbered in execution order") {
  Simulation sim;
  std::vector<EventRecord> seen;
  std::vector<EventRecord> returned;
  sim.set_observer([&](const EventRecord& r) {
    CHECK(sim.now() == r.time);  // the clock has already moved
    seen.push_back(r);
  });
  const EventId gone = sim.schedule_at(0.5, 0, [](Simulation&) {});
  for (int i = 0; i < 5; ++i)
    sim.schedule_at(5.0 - i, i % 2,
                    [](Simulation& s) { s.schedule_in(0.25, 3, [](Simulation&) {}); });
  sim.cancel(gone);
  while (auto r = sim.step()) returned.push_back(*r);
  CHECK(seen == returned);
  REQUIRE(seen.size() == 10);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i].number == i + 1);
  sim.set_observer(nullptr);
  sim.schedule_in(1.0, 0, [](Simulation&) {});
  sim.run();
  CHECK(seen.size() == 10);
  CHECK(sim.executed() == 11);
}

TEST_CASE("handlers of any size run, and their captures are released after running or cancel") {
  Simulation sim;
  auto state = std::make_shared<int>(0);
  std::vector<int> big(100, 1);  // too big to be stored inline: lives on the heap
  int sum = 0;
  sim.schedule_at(1.0, 0, [state](Simulation&) { ++*state; });
  sim.schedule_at(2.0, 0, [big, &sum](Simulation&) {
    for (int v : big) sum += v;
  });
  const EventId dropped = sim.schedule_at(3.0, 0, [state](Simulation&) { *state += 100; });
  std::function<void(Simulation&)> wrapped = [state](Simulation&) { *state += 10; };
  sim.schedule_at(4.0, 0, wrapped);
  CHECK(state.use_count() == 5);  // ours, two handlers, `wrapped` and its copy
  CHECK(sim.cancel(dropped));
  CHECK(state.use_count() == 4);
  sim.run();
  CHECK(*state == 11);
  CHECK(sum == 100);
  CHECK(state.use_count() == 2);  // ours and `wrapped`
}

TEST_CASE("an empty std::function or a null function pointer is rejected as a handler") {
  Simulation sim;
  void (*null_function)(Simulation&) = nullptr;
  CHECK_THROWS_AS(sim.schedule_at(1.0, 0, null_function), std::invalid_argument);
  CHECK_THROWS_AS(sim.schedule_at(1.0, 0, std::function<void(Simulation&)>{}),
                  std::invalid_argument);
  CHECK(sim.pending_count() == 0);
}

TEST_CASE("two identical runs produce identical observer traces") {
  const int runs = sanitized() ? 5 : 30;
  for (int seed = 0; seed < runs; ++seed) {
    const std::string first = random_run(static_cast<std::uint64_t>(seed), 200);
    const std::string second = random_run(static_cast<std::uint64_t>(seed), 200);
    REQUIRE(first.size() > 1000);  // the workload did something
    REQUIRE(first == second);
  }
  CHECK(random_run(1, 200) != random_run(2, 200));
}

TEST_CASE("simulated time never goes backwards") {
  const int runs = sanitized() ? 5 : 30;
  for (int seed = 100; seed < 100 + runs; ++seed) {
    std::vector<Time> times;
    random_run(static_cast<std::uint64_t>(seed), 300, &times);
    REQUIRE(times.size() > 300);
    for (std::size_t i = 1; i < times.size(); ++i) REQUIRE(times[i - 1] <= times[i]);
  }
}

TEST_CASE("a million-event hold run executes every event in order") {
  // Hold model: 1000 pending events, each schedules one successor.
  Simulation sim;
  std::mt19937_64 rng(42);
  constexpr std::uint64_t kEvents = 1'000'000;
  std::uint64_t remaining = kEvents;
  Time last = 0;
  std::uint64_t out_of_order = 0;
  std::function<void(Simulation&)> hold = [&](Simulation& s) {
    if (s.now() < last) ++out_of_order;
    last = s.now();
    if (--remaining >= 1000) s.schedule_in(unit(rng), 0, hold);
  };
  for (int i = 0; i < 1000; ++i) sim.schedule_at(unit(rng), 0, hold);
  sim.run();
  CHECK(sim.executed() == kEvents);
  CHECK(remaining == 0);
  CHECK(out_of_order == 0);
  CHECK(sim.pending_count() == 0);
}
