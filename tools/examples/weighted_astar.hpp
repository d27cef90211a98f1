// Worked example: a user's anytime path planner plugged into the execution
// through the anytime concept (planners/anytime.hpp, sim/path_planner.hpp).
//
// Weighted A* (Pohl 1970): f = g + w h with w >= 1. Inadmissible for w > 1,
// so paths may be up to w times longer than optimal, but the search dives
// toward the goal and expands fewer states, which is what a robot that pays
// for planning may prefer. Interrupted, it answers like A* does (the path to
// the head of the open list). Built on the courier's own resumable AStar
// over an environment that scales the grid: move cost 10, heuristic
// round(10 w) times Manhattan (integer costs; w = 1 is exactly A*).
//
//   courier-examples calibrate --planner weighted-astar --out wa.yaml
//   courier-examples compare --planner weighted-astar --schedulers none,pr1
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "planners/astar.hpp"
#include "sim/grid_environment.hpp"
#include "sim/path_planner.hpp"

namespace courier::examples {

class WeightedGridEnvironment {
 public:
  using State = Cell;
  using Cost = std::int32_t;
  static constexpr Cost kMoveCost = 10;

  WeightedGridEnvironment(const GridEnvironment& grid, double weight);
  bool valid(Cell c) const { return grid_->valid(c); }
  std::size_t id_count() const { return grid_->id_count(); }
  std::size_t id(Cell c) const { return grid_->id(c); }
  Cell state(std::size_t i) const { return grid_->state(i); }
  Cost heuristic(Cell c, Cell goal) const { return weight_ * manhattan(c, goal); }
  template <class Visit>
  void for_each_successor(Cell c, Visit&& visit) const {
    grid_->for_each_successor(c, [&](Cell next, GridEnvironment::Cost) { visit(next, kMoveCost); });
  }

 private:
  const GridEnvironment* grid_;
  Cost weight_;  // round(10 w)
};

// The search: an AnytimeAlgorithm whose answer is a path of cells.
class WeightedAStar {
 public:
  WeightedAStar(const GridEnvironment& grid, Cell from, Cell to, double weight);
  Outcome step(std::uint64_t budget) { return search_.step(budget); }
  Outcome outcome() const { return search_.outcome(); }
  bool done() const { return search_.done(); }
  std::uint64_t work_done() const { return search_.work_done(); }  // expansions
  std::vector<Cell> best() const { return search_.best_path(); }
  double best_cost() const;  // moves along best(); infinite when empty

 private:
  std::unique_ptr<WeightedGridEnvironment> env_;  // the search points to it: keep it in place
  AStar<WeightedGridEnvironment> search_;
};

static_assert(AnytimePathAlgorithm<WeightedAStar>);

// The planner for ExecutionConfig::planner, w >= 1 (std::invalid_argument otherwise).
PathPlanner weighted_astar_planner(double weight);

// Registers "weighted-astar" (w = 2) for --planner (once; later calls do nothing).
void register_weighted_astar_planner();

}  // namespace courier::examples
