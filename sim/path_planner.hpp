// PathPlanner: the anytime path search the execution (and calibration) runs
// for each leg, behind a small type-erased interface, so that a planner
// written outside the sources plugs in without editing them. A* is the
// default; tools/examples/weighted_astar.hpp is a worked example of another.
//
// A planner makes one PathSearch per leg. A PathSearch keeps the anytime
// contract of planners/anytime.hpp (resumable, exact work, never worse with
// more work; tests/planners/anytime_contract_test.cpp states it) with a path
// of cells as its answer: best_path() starts at the leg's start and moves to
// 4-neighbours, and reaches the goal when outcome() is complete. Work units
// are what the scenario's expansion_cost prices (A*: node expansions).
//
// Named planners (register_path_planner) are what `run`, `compare` and
// `calibrate` take with --planner.
#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planners/anytime.hpp"
#include "sim/grid.hpp"
#include "sim/grid_environment.hpp"

namespace courier {

class PathSearch {
 public:
  virtual ~PathSearch() = default;
  virtual Outcome step(std::uint64_t budget) = 0;
  virtual Outcome outcome() const = 0;
  virtual std::uint64_t work_done() const = 0;
  virtual std::vector<Cell> best_path() const = 0;
  bool done() const { return outcome() != Outcome::interrupted; }
};

// An anytime algorithm whose answer is a path of cells.
template <class A>
concept AnytimePathAlgorithm = AnytimeAlgorithm<A> && requires(const A& a) {
  { a.best() } -> std::convertible_to<std::vector<Cell>>;
};

// Any such algorithm as a PathSearch.
template <AnytimePathAlgorithm A>
class AnytimePathSearch final : public PathSearch {
 public:
  explicit AnytimePathSearch(A algorithm) : a_(std::move(algorithm)) {}
  Outcome step(std::uint64_t budget) override { return a_.step(budget); }
  Outcome outcome() const override { return a_.outcome(); }
  std::uint64_t work_done() const override { return a_.work_done(); }
  std::vector<Cell> best_path() const override { return a_.best(); }

 private:
  A a_;
};

// Makes the search for the leg from `from` to `to` on `env`; `env` outlives
// the search. Called concurrently from several threads (compare, calibrate).
using PathPlanner =
    std::function<std::unique_ptr<PathSearch>(const GridEnvironment& env, Cell from, Cell to)>;

// Anytime A* on the grid (GridAStar): the courier's own planner, "astar".
PathPlanner astar_planner();

struct NamedPathPlanner {
  std::string name;  // letters, digits, '-', '_', '.'
  std::string help;  // one line
  PathPlanner make;
  // It reads the world's landmark table (GridEnvironment::landmarks()):
  // runs and calibrations attach one, of the scenario's `planning.landmarks`
  // (sim/landmarks.hpp, world_landmarks). Only such planners accept the key.
  bool landmarks = false;
};

// Adds a named planner. Thread-safe. Throws std::invalid_argument for a taken
// or malformed name, a help of more than one line, or no `make`.
void register_path_planner(NamedPathPlanner planner);
// The planner named `name` ("astar" and "alt", sim/alt_planner.hpp, are
// built in), or null. Entries never move.
const NamedPathPlanner* find_path_planner(std::string_view name);
// "astar, alt, ..." for messages and help.
std::string path_planner_list();

}  // namespace courier
