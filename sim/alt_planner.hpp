// AltAStar: A* on the grid with the landmark lower bound as its heuristic
// (ALT, Goldberg & Harrelson, SODA 2005), the path planner "alt".
//
// The environment is GridEnvironment's (same ids, successors in the same
// order, unit moves) but for heuristic(), which is Landmarks::lower_bound:
// consistent and at least Manhattan, so the paths are as optimal as A*'s and
// the search expands no more states than A* with Manhattan needs (up to
// ties at f = C*); on mazes and game maps, where the true distance is 2-4x
// Manhattan, far fewer. Resumable and interruptible exactly as AStar is: it
// is AStar, over another environment.
//
// The table: the one attached to the GridEnvironment (attach_landmarks;
// the execution attaches the world's, built once per grid and shared by all
// its searches, sim/landmarks.hpp), else the default table for that grid
// from shared_landmarks (one lookup per search: a pass over the grid).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "planners/astar.hpp"
#include "sim/grid_environment.hpp"
#include "sim/landmarks.hpp"
#include "sim/path_planner.hpp"

namespace courier {

class AltEnvironment {
 public:
  using State = Cell;
  using Cost = GridEnvironment::Cost;

  // Both must outlive the environment; `table` is for env's grid.
  AltEnvironment(const GridEnvironment& env, const Landmarks& table) : env_(&env), table_(&table) {}
  bool valid(Cell c) const { return env_->valid(c); }
  std::size_t id_count() const { return env_->id_count(); }
  std::size_t id(Cell c) const { return env_->id(c); }
  Cell state(std::size_t i) const { return env_->state(i); }
  Cost heuristic(Cell c, Cell goal) const { return table_->lower_bound(c, goal); }
  template <class Visit>
  void for_each_successor(Cell c, Visit&& visit) const {
    env_->for_each_successor(c, visit);
  }

 private:
  const GridEnvironment* env_;
  const Landmarks* table_;
};

static_assert(AStarEnvironment<AltEnvironment>);

// The search: an AnytimePathAlgorithm (AStar's members, forwarded).
class AltAStar {
 public:
  using Cost = AltEnvironment::Cost;
  // `env` outlives the search; the table is env.landmarks() or, when none is
  // attached, shared_landmarks' default for env's grid.
  AltAStar(const GridEnvironment& env, Cell from, Cell to);
  // With this table instead (for env's grid; not null).
  AltAStar(const GridEnvironment& env, std::shared_ptr<const Landmarks> table, Cell from, Cell to);

  Outcome step(std::uint64_t budget) { return search_.step(budget); }
  Outcome outcome() const { return search_.outcome(); }
  bool done() const { return search_.done(); }
  std::uint64_t work_done() const { return search_.work_done(); }  // expansions
  std::vector<Cell> best() const { return search_.best_path(); }
  std::vector<Cell> best_path() const { return search_.best_path(); }
  Cost best_cost() const { return search_.best_cost(); }
  std::uint64_t generated() const { return search_.generated(); }
  std::size_t open_size() const { return search_.open_size(); }
  std::size_t memory_bytes() const { return search_.memory_bytes(); }  // the table not counted
  const Landmarks& landmarks() const { return *table_; }

 private:
  std::shared_ptr<const Landmarks> table_;
  std::unique_ptr<AltEnvironment> env_;  // the search points to it: keep it in place
  AStar<AltEnvironment> search_;
};

static_assert(AnytimePathAlgorithm<AltAStar>);

// The planner "alt" (registered beside "astar"; NamedPathPlanner::landmarks
// set, so runs and calibrations attach the world's table).
PathPlanner alt_planner();

}  // namespace courier
