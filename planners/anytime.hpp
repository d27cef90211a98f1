// The one small interface every anytime algorithm in planners/ follows.
//
// An anytime algorithm (Dean & Boddy 1988) can be stopped after any amount of
// work and still answer, and answers better with more work. Ours count work in
// algorithm-specific units (A*: node expansions; 2-opt: exchanges) and never
// look at a clock: what a unit costs in simulated seconds is the caller's
// business (planning.expansion_cost, the exchange time t0).
//
// Each algorithm exposes, with these names:
//   Outcome step(std::uint64_t budget);  // do at most `budget` more units
//   std::uint64_t work_done() const;     // units done since construction
//   Outcome outcome() const;             // how the last step ended
//   ...best()...                         // current best answer, at any time
// and resuming with k more units gives exactly what one uninterrupted run of
// the total would have given. Interruption is a value: step() returns, never
// throws.
#pragma once

#include <cstdint>
#include <string_view>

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

}  // namespace courier
