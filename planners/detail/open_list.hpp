// OpenList: A*'s priority queue, a Boost.Heap d-ary heap with a one-entry
// front slot that lets most pushes skip the heap.
//
// Why: with ties toward larger g, A* on grids mostly expands a successor of
// the state it has just expanded (it "dives"). That successor is then the
// least entry of all, so holding it in `front_` instead of the heap saves a
// push and a pop, the costliest operations of the search.
//
// Invariant: front_, when present (has_front_), precedes every heap entry. Because
// `Later` is a strict total order on the entries ever pushed (A* never
// pushes the same entry twice), the pops are exactly those of one heap over
// all entries: the slot changes the speed, never the order.
#pragma once

#include <boost/heap/d_ary_heap.hpp>
#include <cassert>
#include <cstddef>

namespace courier::detail {

// `Later(a, b)`: a is popped after b (Boost.Heap's max-heap convention).
template <class Entry, class Later>
class OpenList {
 public:
  bool empty() const { return !has_front_ && heap_.empty(); }
  std::size_t size() const { return heap_.size() + (has_front_ ? 1 : 0); }

  const Entry& top() const {
    assert(!empty());
    return has_front_ ? front_ : heap_.top();
  }

  void push(const Entry& e) {
    if (has_front_) {
      if (later_(front_, e)) {
        heap_.push(front_);
        front_ = e;
      } else {
        heap_.push(e);
      }
    } else if (heap_.empty() || !later_(e, heap_.top())) {
      front_ = e;
      has_front_ = true;
    } else {
      heap_.push(e);
    }
  }

  void pop() {
    assert(!empty());
    if (has_front_) {
      has_front_ = false;
    } else {
      heap_.pop();
    }
  }

  // Every entry, in no particular order.
  template <class Visit>
  void for_each(Visit&& visit) const {
    if (has_front_) visit(front_);
    for (const Entry& e : heap_) visit(e);
  }

 private:
  using Heap = boost::heap::d_ary_heap<Entry, boost::heap::arity<4>, boost::heap::compare<Later>>;
  Later later_;
  Entry front_{};  // meaningful only while has_front_
  bool has_front_ = false;
  Heap heap_;
};

}  // namespace courier::detail
