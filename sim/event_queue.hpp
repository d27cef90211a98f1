// The kernel's pending events: a priority queue of small keys over a slot
// table of payloads (the handlers), on Boost.Heap's 4-ary heap.
//
// Ordering rule (part of the contract; tests/sim/event_queue_test.cpp checks
// it). Events leave the queue in increasing (time, kind, insertion number):
//   1. earlier time first;
//   2. at equal time, lower kind first (kinds are priorities the caller picks);
//   3. at equal time and kind, earlier insertion first (FIFO).
// The insertion number is a per-queue counter, never an address or a hash, so
// the same sequence of calls gives the same order on every machine and run.
// (SimGrid orders same-time events by pointer address; we must not.)
//
// Complexity, n = entries in the heap (pending events, plus cancelled ones not
// yet dropped; compaction keeps that below about 2x the pending count):
//
//   operation        cost
//   push             O(log n)            sift-up in a 4-ary heap
//   pop              O(log n)            sift-down, plus dropping cancelled tops
//   top, empty       O(1)                the top is always a pending event
//   cancel           O(1) + amortised O(log n) for dropping / compaction
//   pending, size    O(1)
//
// Why a slot table: payloads (the kernel's handlers, with captured state)
// never move inside the heap. A heap entry is 16 bytes (time, kind,
// slot), so sifting moves keys only. The insertion number lives in the slot
// and is read only to break a tie of time and kind.
//
// Why 4-ary (measured with tools/benchmarks/kernel_bench): half the depth of
// a binary heap, so fewer cache misses per pop once the heap outgrows the
// caches. Against boost::heap::priority_queue (binary) it was up to ~10%
// faster at 1e6 pending events and 5-10% slower at 1e3, where its extra
// comparisons per level cost more than the misses saved; we favour the large
// queue. Aligning sibling groups to cache lines (LaMarca & Ladner 1996) gave
// no measurable gain, so it is not done.
//
// Trap: cancellation is lazy. cancel() releases the payload (and its captured
// state) at once and flags the slot, but the heap entry stays, and so does
// the slot's insertion number, until the entry reaches the top or a
// compaction drops it; only then is the slot reused. That keeps every heap
// entry's key fixed while it is in the heap, which the heap needs. An EventId
// is only meaningful to the queue that issued it.
#pragma once

#include <cassert>
#include <cmath>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/heap/d_ary_heap.hpp>

namespace courier {

using Time = double;  // simulated seconds

// Names one scheduled event. `value` is its insertion number (0, 1, 2, ... in
// the order events were scheduled), which is also the final tie-breaker.
// `slot` tells the queue where the payload lives; it is not part of the
// identity (equal values always have equal slots) and callers never need it.
struct EventId {
  std::uint64_t value = 0;
  std::uint32_t slot = 0;
  friend constexpr bool operator==(EventId a, EventId b) { return a.value == b.value; }
  friend constexpr auto operator<=>(EventId a, EventId b) { return a.value <=> b.value; }
};

// What the queue orders by, for one pending event.
struct EventKey {
  Time time = 0;
  int kind = 0;
  EventId id;  // id.value is the insertion number
};

// Payload: default-constructible and movable (e.g. std::function).
template <class Payload>
class EventQueue {
 public:
  struct Popped {
    EventKey key;
    Payload payload;
  };

  EventQueue() : slots_(std::make_unique<std::vector<Slot>>()), heap_(Later{slots_.get()}) {}

  // t must be finite (std::invalid_argument otherwise).
  EventId push(Time t, int kind, Payload payload) {
    if (!std::isfinite(t)) throw std::invalid_argument("EventQueue::push: time is not finite");
    const std::uint32_t slot = acquire_slot();
    const std::uint64_t seq = next_seq_;
    Slot& s = (*slots_)[slot];
    s.seq = seq;  // before the sift-up, whose tie-breaks read it
    try {
      s.payload = std::move(payload);
      heap_.push(Entry{t, kind, slot});
    } catch (...) {  // e.g. bad_alloc: leave the queue as it was
      s.seq = kFree;
      s.payload = Payload{};
      free_.push_back(slot);
      throw;
    }
    ++next_seq_;
    ++live_;
    return {seq, slot};
  }

  // Removes a pending event. Returns whether it was pending; false for an
  // event already popped or cancelled, or an id this queue never issued.
  bool cancel(EventId id) {
    if (!pending(id)) return false;
    Slot& s = (*slots_)[id.slot];
    s.seq |= kCancelled;
    s.payload = Payload{};
    --live_;
    drop_cancelled_top();
    const std::size_t cancelled = heap_.size() - live_;
    if (cancelled > kCompactMin && cancelled > live_) compact();
    return true;
  }

  bool pending(EventId id) const {
    return id.slot < slots_->size() && (*slots_)[id.slot].seq == id.value;
  }
  std::size_t size() const { return live_; }  // pending events only
  bool empty() const { return live_ == 0; }

  // The next event's key. Precondition: !empty().
  EventKey top() const {
    assert(!empty());
    const Entry& e = heap_.top();
    return {e.time, e.kind, {(*slots_)[e.slot].seq, e.slot}};
  }

  // Removes and returns the next event. Precondition: !empty().
  Popped pop() {
    assert(!empty());
    const Entry e = heap_.top();
    heap_.pop();
    if (!heap_.empty()) prefetch_slot(heap_.top().slot);
    Slot& s = (*slots_)[e.slot];
    // The moved-from payload stays in the slot until reuse (the kernel's
    // handlers and smart pointers leave theirs empty).
    Popped out{{e.time, e.kind, {s.seq, e.slot}}, std::move(s.payload)};
    release(e.slot);
    --live_;
    drop_cancelled_top();
    return out;
  }

 private:
  static constexpr std::uint64_t kCancelled = std::uint64_t{1} << 63;  // flag in Slot::seq
  static constexpr std::uint64_t kFree = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::size_t kCompactMin = 1024;

  // 32-byte aligned: with the kernel's 24-byte handler a slot is exactly
  // 32 bytes and never straddles two cache lines (so one prefetch covers it).
  struct alignas(32) Slot {
    // The held event's insertion number (| kCancelled once cancelled), or
    // kFree. Insertion numbers stay below 2^63.
    std::uint64_t seq = kFree;
    Payload payload{};
  };
  struct Entry {
    Time time;
    int kind;
    std::uint32_t slot;
  };
  // "a runs after b". Only a tie of time and kind reads the insertion
  // numbers, which cancellation never changes (the flag is masked off).
  struct Later {
    const std::vector<Slot>* slots;
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.time != b.time) return a.time > b.time;
      if (a.kind != b.kind) return a.kind > b.kind;
      return ((*slots)[a.slot].seq & ~kCancelled) > ((*slots)[b.slot].seq & ~kCancelled);
    }
  };

  // The next pop will need this slot. With many pending events the slot
  // table is far larger than the caches; fetching the slot now hides that
  // miss behind this event's dispatch and the next sift-down.
  void prefetch_slot(std::uint32_t slot) const { __builtin_prefetch(slots_->data() + slot); }

  bool cancelled(const Entry& e) const { return ((*slots_)[e.slot].seq & kCancelled) != 0; }

  std::uint32_t acquire_slot() {
    if (!free_.empty()) {
      const std::uint32_t s = free_.back();
      free_.pop_back();
      return s;
    }
    if (slots_->size() >= std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("EventQueue: too many pending events");
    slots_->emplace_back();
    return static_cast<std::uint32_t>(slots_->size() - 1);
  }

  // The slot's heap entry is gone: the slot may now be reused.
  void release(std::uint32_t slot) {
    (*slots_)[slot].seq = kFree;
    free_.push_back(slot);
  }

  // Keeps the invariant that the heap's top, if any, is a pending event.
  // Costs nothing while no cancelled entry is in the heap.
  void drop_cancelled_top() {
    while (heap_.size() != live_ && cancelled(heap_.top())) {
      const std::uint32_t slot = heap_.top().slot;
      heap_.pop();
      release(slot);
    }
  }

  // Rebuilds the heap from its pending entries once cancelled ones outnumber
  // them.
  void compact() {
    std::vector<Entry> keep;
    keep.reserve(live_);
    for (const Entry& e : heap_) {
      if (cancelled(e))
        release(e.slot);
      else
        keep.push_back(e);
    }
    heap_.clear();
    for (const Entry& e : keep) heap_.push(e);
  }

  // Behind a pointer so that the heap's comparator can hold its address
  // across moves of the queue.
  std::unique_ptr<std::vector<Slot>> slots_;
  boost::heap::d_ary_heap<Entry, boost::heap::arity<4>, boost::heap::compare<Later>> heap_;
  std::vector<std::uint32_t> free_;  // LIFO: a freed slot is reused first (warm in cache)
  std::uint64_t next_seq_ = 0;
  std::size_t live_ = 0;
};

}  // namespace courier
