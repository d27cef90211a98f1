// AStar: a resumable, anytime A* over a small environment interface.
//
// Algorithm: A* (Hart, Nilsson & Raphael 1968). With an admissible and
// consistent heuristic the path is optimal once the goal is expanded, and no
// state is expanded twice. Anytime: interrupted, best_path() answers with the
// path to the head of the open list, the Time-Bounded A* convention
// (Bjornsson, Bulitko & Sturtevant, IJCAI 2009), or to the goal itself once
// it has been generated. Resumable: the search is explicit state, so
// step(a) then step(b) does exactly what step(a + b) does (same pops, same
// counters, same paths), and all ties are broken by a total order, so the
// result never depends on the heap's internals.
//
// Shape (HOG2's TemplateAStar, OMPL's planners): construct with (env, start,
// goal), then call step(budget) as often as wanted: an AnytimeAlgorithm
// (planners/anytime.hpp).
//
// Environment concept (like Boost.Graph's; checked by AStarEnvironment).
// With `e` a const Env, `s`, `t` States, `i` a std::size_t:
//   Env::State                   copyable value naming a state
//   Env::Cost                    signed arithmetic type of g, h and move costs
//   e.valid(s) -> bool           s is a state of the problem (grid: a free cell
//                                inside the map); false makes the search invalid
//   e.id_count() -> size_t       ids lie in [0, id_count()) (not all need be
//                                used), id_count() <= 2^32 - 1
//   e.id(s) -> size_t            one-to-one from valid states to ids
//   e.state(i) -> State          its inverse
//   e.heuristic(s, t) -> Cost    estimate of the cost from s to goal t;
//                                admissible and consistent for optimality
//   e.for_each_successor(s, f)   calls f(State next, Cost move_cost) once per
//                                valid successor of s, in a fixed order;
//                                move_cost > 0
// Locality: the store keeps per-state data in pages of 256 consecutive ids,
// so an environment should give neighbouring states nearby ids (the grid
// numbers cells in 16 x 16 tiles: one tile, one page).
//
// Memory: per search O(states generated), never O(id_count()): a page (256
// nodes of sizeof(Cost) + 4 bytes) per touched tile, plus 12 bytes per open
// entry (for Cost = int32). Open entries are lazy duplicates: a state whose
// g improves is pushed again and the older entry skipped when it surfaces.
// The open list is a Boost.Heap d-ary heap with a one-entry front slot
// (planners/detail/open_list.hpp) that the dive toward the goal mostly uses,
// skipping the heap. Measured (tools/benchmarks/astar_bench.cpp, test
// "a suspended search's memory ..."): a finished leg of a 64 x 64 standard
// world holds about 14 KiB (max ~75 KiB), whatever the world's size.
//
// Trap: the search keeps a pointer to the environment, which must outlive it
// and must not change while the search lives. A search is movable, not
// copyable.
#pragma once

#include <cassert>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "planners/anytime.hpp"
#include "planners/detail/open_list.hpp"
#include "planners/detail/paged_store.hpp"

namespace courier {

namespace detail {
// A successor callback, to check for_each_successor in the concept.
template <class State, class Cost>
struct SuccessorProbe {
  void operator()(const State&, Cost) const {}
};
}  // namespace detail

template <class E>
concept AStarEnvironment = std::copyable<typename E::State> &&
    std::is_arithmetic_v<typename E::Cost> && std::is_signed_v<typename E::Cost> &&
    requires(const E& e, const typename E::State& s, std::size_t i) {
  { e.valid(s) } -> std::convertible_to<bool>;
  { e.id_count() } -> std::convertible_to<std::size_t>;
  { e.id(s) } -> std::convertible_to<std::size_t>;
  { e.state(i) } -> std::convertible_to<typename E::State>;
  { e.heuristic(s, s) } -> std::convertible_to<typename E::Cost>;
  e.for_each_successor(s, detail::SuccessorProbe<typename E::State, typename E::Cost>{});
};

// Ids per page of the node store: environments should number states so that
// neighbours tend to share a page (see "Locality" above).
inline constexpr std::size_t kAStarPageIds = 256;

// How the open list orders states of equal f. Toward larger g (the default,
// docs/model.md) dives toward the goal and expands far fewer states on grids;
// toward smaller g is the textbook worst case, kept for measurement.
enum class TieBreak { larger_g, smaller_g };

struct AStarOptions {
  TieBreak ties = TieBreak::larger_g;
};

template <AStarEnvironment Env>
class AStar {
 public:
  using State = typename Env::State;
  using Cost = typename Env::Cost;

  // Outcome is invalid (and stays so) when start or goal is not env.valid().
  AStar(const Env& env, State start, State goal, AStarOptions options = {});

  // Expands at most `budget` more states. Ends complete when the goal is
  // expanded (popping the goal counts as one expansion), exhausted when the
  // open list empties, interrupted when the budget runs out first. Once
  // complete, exhausted or invalid, further calls do nothing.
  Outcome step(std::uint64_t budget);

  std::uint64_t work_done() const { return expansions_; }  // expansions so far
  Outcome outcome() const { return outcome_; }
  bool done() const { return outcome_ != Outcome::interrupted; }

  // The best path so far as states from the start: to the goal once it has
  // been generated (optimal once complete), else to the open list's least f,
  // ties toward least h, then least id (under TieBreak::larger_g that is the
  // head of the open list, whose g is optimal). Empty when invalid or
  // exhausted.
  std::vector<State> best_path() const;
  std::vector<State> best() const { return best_path(); }  // AnytimeAlgorithm's name
  // The cost of best_path(): g of its last state (optimal once complete);
  // std::numeric_limits<Cost>::max() when it is empty.
  Cost best_cost() const;

  std::uint64_t generated() const { return generated_; }  // pushes on the open list
  std::size_t open_size() const { return open_.size(); }  // including stale entries
  // Heap bytes held by this search (node pages, page table, open list).
  std::size_t memory_bytes() const { return nodes_.memory_bytes() + open_.size() * sizeof(Entry); }

 private:
  static constexpr Cost kUnseen = std::numeric_limits<Cost>::max();
  struct Node {
    Cost g;  // kUnseen until generated
    std::uint32_t parent;
  };
  // `key` is -g (ties toward larger g) or +g: a smaller key is popped first.
  struct Entry {
    Cost f;
    Cost key;
    std::uint32_t id;
  };
  struct PoppedLater {  // boost::heap is a max-heap: "a < b" means a after b
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.key != b.key) return a.key > b.key;
      return a.id > b.id;
    }
  };

  Cost g_of(const Entry& e) const { return larger_g_ ? -e.key : e.key; }
  bool live(const Entry& e) { return nodes_[e.id].g == g_of(e); }
  void drop_stale() {
    while (!open_.empty() && !live(open_.top())) open_.pop();
  }
  void push(State s, std::uint32_t id, Cost g) {
    const Cost h = env_->heuristic(s, goal_);
    open_.push(Entry{g + h, larger_g_ ? -g : g, id});
    ++generated_;
  }
  void expand(const Entry& head);
  std::uint32_t endpoint() const;

  const Env* env_;
  State start_;
  State goal_;
  bool larger_g_;
  std::uint32_t start_id_ = 0;
  std::uint32_t goal_id_ = 0;
  Outcome outcome_ = Outcome::interrupted;
  std::uint64_t expansions_ = 0;
  std::uint64_t generated_ = 0;
  detail::PagedStore<Node, 8> nodes_{Node{kUnseen, 0}};
  static_assert(decltype(nodes_)::kPageSize == kAStarPageIds);
  detail::OpenList<Entry, PoppedLater> open_;
};

template <AStarEnvironment Env>
AStar<Env>::AStar(const Env& env, State start, State goal, AStarOptions options)
    : env_(&env), start_(start), goal_(goal), larger_g_(options.ties == TieBreak::larger_g) {
  assert(env.id_count() <= std::size_t{std::numeric_limits<std::uint32_t>::max()});
  if (!env.valid(start) || !env.valid(goal)) {
    outcome_ = Outcome::invalid;
    return;
  }
  start_id_ = static_cast<std::uint32_t>(env.id(start));
  goal_id_ = static_cast<std::uint32_t>(env.id(goal));
  nodes_[start_id_] = Node{Cost{0}, start_id_};
  push(start, start_id_, Cost{0});
}

template <AStarEnvironment Env>
Outcome AStar<Env>::step(std::uint64_t budget) {
  // Invariant between calls: the open list's head is live (or it is empty),
  // so the endpoint is readable without popping.
  while (outcome_ == Outcome::interrupted) {
    if (open_.empty()) {
      outcome_ = Outcome::exhausted;
    } else if (budget == 0) {
      break;
    } else {
      --budget;
      const Entry head = open_.top();
      open_.pop();
      ++expansions_;
      if (head.id == goal_id_) {
        outcome_ = Outcome::complete;
      } else {
        expand(head);
        drop_stale();
      }
    }
  }
  return outcome_;
}

template <AStarEnvironment Env>
void AStar<Env>::expand(const Entry& head) {
  const Cost g = g_of(head);
  env_->for_each_successor(env_->state(head.id), [&](const State& next, Cost move_cost) {
    const auto id = static_cast<std::uint32_t>(env_->id(next));
    Node& node = nodes_[id];
    const Cost next_g = g + move_cost;
    if (next_g < node.g) {
      node = Node{next_g, head.id};
      push(next, id, next_g);
    }
  });
}

template <AStarEnvironment Env>
std::uint32_t AStar<Env>::endpoint() const {
  const Node* goal = nodes_.find(goal_id_);
  if (goal != nullptr && goal->g != kUnseen) return goal_id_;
  if (larger_g_) return open_.top().id;  // live by the invariant of step()
  // Ties toward smaller g put the largest h first among equal f: scan the
  // live entries for the least (f, -g, id) instead.
  PoppedLater later;
  bool found = false;
  Entry best{};
  open_.for_each([&](const Entry& e) {
    const Cost g = g_of(e);
    if (nodes_.find(e.id)->g != g) return;  // stale
    const Entry key{e.f, -g, e.id};
    if (!found || later(best, key)) best = key;
    found = true;
  });
  assert(found);
  return best.id;
}

template <AStarEnvironment Env>
typename AStar<Env>::Cost AStar<Env>::best_cost() const {
  if (outcome_ == Outcome::invalid || outcome_ == Outcome::exhausted) return kUnseen;
  return nodes_.find(endpoint())->g;
}

template <AStarEnvironment Env>
std::vector<typename AStar<Env>::State> AStar<Env>::best_path() const {
  std::vector<State> path;
  if (outcome_ == Outcome::invalid || outcome_ == Outcome::exhausted) return path;
  for (std::uint32_t id = endpoint();; id = nodes_.find(id)->parent) {
    path.push_back(env_->state(id));
    if (id == start_id_) break;
  }
  return {path.rbegin(), path.rend()};
}

namespace detail {
// The least environment AStarEnvironment accepts (a concept archetype, as in
// Boost's concept checks): declarations only, never called.
struct AStarEnvironmentArchetype {
  using State = int;
  using Cost = int;
  bool valid(State) const;
  std::size_t id_count() const;
  std::size_t id(State) const;
  State state(std::size_t) const;
  Cost heuristic(State, State) const;
  template <class F>
  void for_each_successor(State, F&&) const;
};
}  // namespace detail

static_assert(AStarEnvironment<detail::AStarEnvironmentArchetype>);
static_assert(AnytimeAlgorithm<AStar<detail::AStarEnvironmentArchetype>>);

}  // namespace courier
