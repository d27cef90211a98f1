// The one small interface every anytime algorithm in planners/ follows.
//
// An anytime algorithm (Dean & Boddy 1988) can be stopped after any amount of
// work and still answer, and answers better with more work. Ours count work in
// algorithm-specific units (A*: node expansions; 2-opt: exchanges) and never
// look at a clock: what a unit costs in simulated seconds is the caller's
// business (planning.expansion_cost, the exchange time t0).
//
// Each algorithm satisfies AnytimeAlgorithm below, whose syntax the compiler
// checks and whose meaning it cannot:
//   - step(k) then step(m) leaves exactly the state step(k + m) would have
//     left: same answer, same counters (resumable);
//   - step(0) does nothing; step(k) does exactly k units unless it ends the
//     run earlier (done() afterwards), then at most k;
//   - once done(), step() changes nothing;
//   - the answer never gets worse as work is added, in the algorithm's own
//     sense (a tour never gets longer; an A* path stays a path from the
//     start, and once complete it is optimal).
// Interruption is a value: step() returns, never throws.
// tests/planners/anytime_contract_test.cpp checks all of these on every
// algorithm here.
#pragma once

#include <concepts>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace courier {

enum class Outcome {
  interrupted,  // the budget ran out; more work may improve the answer
  complete,     // converged: optimal path found, or a local optimum reached
  exhausted,    // nothing left to try and no answer exists (goal unreachable)
  invalid,      // the problem itself is malformed (e.g. a blocked start)
};

constexpr std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::interrupted:
      return "interrupted";
    case Outcome::complete:
      return "complete";
    case Outcome::exhausted:
      return "exhausted";
    case Outcome::invalid:
      return "invalid";
  }
  return "?";
}

// The anytime contract (see above), with `a` a T and `c` a const T:
//   a.step(budget) -> Outcome   do at most `budget` more units; how it ended
//   c.outcome()    -> Outcome   how the last step ended (interrupted before any)
//   c.done()       -> bool      outcome() != interrupted: no more work possible
//   c.work_done()  -> uint64_t  units done since construction
//   c.best()                    the current best answer, at any time
//   c.best_cost()  -> number    what best() costs (tour length, path cost)
template <class T>
concept AnytimeAlgorithm = std::movable<T> && requires(T& a, const T& c, std::uint64_t budget) {
  { a.step(budget) } -> std::same_as<Outcome>;
  { c.outcome() } -> std::same_as<Outcome>;
  { c.done() } -> std::same_as<bool>;
  { c.work_done() } -> std::same_as<std::uint64_t>;
  c.best();
  requires !std::is_void_v<decltype(c.best())>;
  requires std::is_arithmetic_v<std::remove_cvref_t<decltype(c.best_cost())>>;
};

}  // namespace courier
