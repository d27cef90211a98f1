// The event queue's contract: (time, kind, insertion) order, and cancellation,
// checked on small hand-made cases and against an independent reference
// (std::set ordered by a tuple) over many random operation sequences.
#include "sim/event_queue.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

namespace {

using courier::EventId;
using courier::EventQueue;
using courier::Time;

std::vector<int> drain(EventQueue<int>& q) {
  std::vector<int> out;
  while (!q.empty()) out.push_back(q.pop().payload);
  return out;
}

bool sanitized() {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s != nullptr && s[0] == '1';
}

// An integer in [0, n): portable, unlike the std distributions (the modulo
// bias is irrelevant here).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) { return rng() % n; }

}  // namespace

TEST_CASE("events leave the queue by time, then kind, then insertion order") {
  EventQueue<int> q;
  q.push(2.0, 0, 1);
  q.push(1.0, 5, 2);
  q.push(1.0, -3, 3);
  q.push(1.0, 5, 4);
  q.push(0.5, 9, 5);
  q.push(1.0, -3, 6);
  q.push(2.0, 0, 7);
  CHECK(drain(q) == std::vector<int>{5, 3, 6, 2, 4, 1, 7});
}

TEST_CASE("ids carry the insertion number and compare by it") {
  EventQueue<int> q;
  const EventId a = q.push(3.0, 0, 0);
  const EventId b = q.push(1.0, 0, 0);
  CHECK(a.value == 0);
  CHECK(b.value == 1);
  CHECK(a < b);
  CHECK(a != b);
  const auto popped = q.pop();
  CHECK(popped.key.id == b);
  CHECK(popped.key.time == 1.0);
}

TEST_CASE("a cancelled event never leaves the queue and no longer counts as pending") {
  EventQueue<int> q;
  q.push(1.0, 0, 1);
  const EventId mid = q.push(2.0, 0, 2);
  const EventId first = q.push(0.5, 0, 3);
  q.push(3.0, 0, 4);
  CHECK(q.size() == 4);
  CHECK(q.cancel(mid));
  CHECK(q.cancel(first));  // the top itself
  CHECK_FALSE(q.pending(mid));
  CHECK(q.size() == 2);
  CHECK(q.top().time == 1.0);
  CHECK(drain(q) == std::vector<int>{1, 4});
}

TEST_CASE("cancel returns false for a popped, an already cancelled, or an unknown id") {
  EventQueue<int> q;
  const EventId a = q.push(1.0, 0, 1);
  const EventId b = q.push(2.0, 0, 2);
  CHECK(q.pop().key.id == a);
  CHECK_FALSE(q.cancel(a));
  CHECK(q.cancel(b));
  CHECK_FALSE(q.cancel(b));
  CHECK_FALSE(q.cancel(EventId{12345, 0}));
  CHECK_FALSE(q.cancel(EventId{0, 99}));
  CHECK(q.empty());
}

TEST_CASE("an id stays dead when a later event reuses its slot") {
  EventQueue<int> q;
  const EventId old_id = q.push(1.0, 0, 1);
  q.pop();
  const EventId new_id = q.push(1.0, 0, 2);
  CHECK(new_id.slot == old_id.slot);  // reused, so only the value tells them apart
  CHECK_FALSE(q.pending(old_id));
  CHECK_FALSE(q.cancel(old_id));
  CHECK(q.pending(new_id));
}

TEST_CASE("a cancelled slot is not reused while its entry is still in the heap") {
  // Regression for the lazy scheme: if the slot were handed out at cancel
  // time, the stale entry would inherit the new event's insertion number and
  // the tie order of equal (time, kind) events would break.
  EventQueue<int> q;
  q.push(1.0, 0, 1);
  const EventId b = q.push(5.0, 0, 2);
  q.push(5.0, 0, 3);
  CHECK(q.cancel(b));
  const EventId d = q.push(5.0, 0, 4);
  CHECK(d.slot != b.slot);
  CHECK(drain(q) == std::vector<int>{1, 3, 4});
}

TEST_CASE("push rejects NaN and infinite times") {
  EventQueue<int> q;
  CHECK_THROWS_AS(q.push(std::numeric_limits<double>::quiet_NaN(), 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(q.push(std::numeric_limits<double>::infinity(), 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(q.push(-std::numeric_limits<double>::infinity(), 0, 0), std::invalid_argument);
  CHECK(q.empty());
}

TEST_CASE("random pushes, pops and cancels match a reference ordered set") {
  // Times and kinds come from tiny ranges so that ties are the rule, and
  // bursts of cancels force compaction (more than 1024 cancelled entries).
  const int instances = sanitized() ? 20 : 200;
  for (int instance = 0; instance < instances; ++instance) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(instance));
    EventQueue<int> q;
    using Ref = std::tuple<Time, int, std::uint64_t>;  // the ordering key
    std::set<Ref> ref;
    std::unordered_map<std::uint64_t, Ref> live;  // by insertion number
    std::vector<EventId> issued;
    const bool heavy = instance % 10 == 0;  // long runs with bursts of cancels
    const int ops = heavy ? 20000 : 600;
    for (int op = 0; op < ops; ++op) {
      const std::uint64_t r = below(rng, 100);
      if (r < 50) {
        const Time t = static_cast<Time>(below(rng, 8)) * 0.25 + static_cast<Time>(op / 1000);
        const int kind = static_cast<int>(below(rng, 3)) - 1;
        const EventId id = q.push(t, kind, static_cast<int>(issued.size()));
        ref.insert({t, kind, id.value});
        live[id.value] = {t, kind, id.value};
        issued.push_back(id);
      } else if (r < 75 || (heavy && r < 95)) {
        if (issued.empty()) continue;
        const EventId id = issued[below(rng, issued.size())];
        const auto it = live.find(id.value);
        const bool was_live = it != live.end();
        if (was_live) {
          ref.erase(it->second);
          live.erase(it);
        }
        REQUIRE(q.cancel(id) == was_live);
        REQUIRE_FALSE(q.pending(id));
      } else if (!ref.empty()) {
        REQUIRE(!q.empty());
        const auto got = q.pop();
        const Ref want = *ref.begin();
        ref.erase(ref.begin());
        live.erase(std::get<2>(want));
        REQUIRE(std::tuple{got.key.time, got.key.kind, got.key.id.value} == want);
        REQUIRE(got.payload == static_cast<int>(got.key.id.value));
      }
      REQUIRE(q.size() == ref.size());
      if (!ref.empty()) REQUIRE(q.top().id.value == std::get<2>(*ref.begin()));
    }
    for (const Ref& want : ref) REQUIRE(q.pop().key.id.value == std::get<2>(want));
    REQUIRE(q.empty());
  }
}

TEST_CASE("a cancelled payload's captured state is released at once") {
  EventQueue<std::shared_ptr<int>> q;
  auto state = std::make_shared<int>(7);
  q.push(1.0, 0, nullptr);
  const EventId id = q.push(2.0, 0, state);  // not the top: its entry stays in the heap
  CHECK(state.use_count() == 2);
  CHECK(q.cancel(id));
  CHECK(state.use_count() == 1);
  CHECK(q.size() == 1);
}

TEST_CASE("mass cancellation keeps the order of the survivors") {
  // 5000 events, 4000 cancelled: enough to trigger compaction (more than
  // 1024 cancelled entries, outnumbering the pending ones).
  EventQueue<int> q;
  std::mt19937_64 rng(7);
  using Ref = std::tuple<Time, int, std::uint64_t>;
  std::vector<std::pair<EventId, Ref>> all;
  for (int i = 0; i < 5000; ++i) {
    const Time t = static_cast<Time>(below(rng, 50));
    const int kind = static_cast<int>(below(rng, 2));
    const EventId id = q.push(t, kind, i);
    all.push_back({id, {t, kind, id.value}});
  }
  std::set<Ref> survivors;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i % 5 == 0)
      survivors.insert(all[i].second);
    else
      REQUIRE(q.cancel(all[i].first));
  }
  CHECK(q.size() == 1000);
  for (const Ref& want : survivors) {
    const auto got = q.pop();
    REQUIRE(std::tuple{got.key.time, got.key.kind, got.key.id.value} == want);
  }
  CHECK(q.empty());
}

TEST_CASE("a moved queue keeps its events and its tie order") {
  EventQueue<int> q;
  q.push(1.0, 0, 1);
  q.push(1.0, 0, 2);
  EventQueue<int> moved(std::move(q));
  moved.push(1.0, 0, 3);  // ties read insertion numbers through the moved slot table
  moved.push(0.5, 0, 4);
  CHECK(drain(moved) == std::vector<int>{4, 1, 2, 3});
}
