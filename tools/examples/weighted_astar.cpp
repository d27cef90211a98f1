#include "tools/examples/weighted_astar.hpp"

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace courier::examples {
namespace {

double checked_weight(double weight) {
  if (!(weight >= 1 && weight <= 100))
    throw std::invalid_argument("weighted A*: the weight must lie in [1, 100]");
  return weight;
}

}  // namespace

WeightedGridEnvironment::WeightedGridEnvironment(const GridEnvironment& grid, double weight)
    : grid_(&grid), weight_(static_cast<Cost>(std::lround(checked_weight(weight) * kMoveCost))) {}

WeightedAStar::WeightedAStar(const GridEnvironment& grid, Cell from, Cell to, double weight)
    : env_(std::make_unique<WeightedGridEnvironment>(grid, weight)), search_(*env_, from, to) {}

double WeightedAStar::best_cost() const {
  const std::vector<Cell> path = best();
  return path.empty() ? std::numeric_limits<double>::infinity()
                      : static_cast<double>(path.size() - 1);
}

PathPlanner weighted_astar_planner(double weight) {
  checked_weight(weight);
  return [weight](const GridEnvironment& env, Cell from, Cell to) -> std::unique_ptr<PathSearch> {
    return std::make_unique<AnytimePathSearch<WeightedAStar>>(WeightedAStar(env, from, to, weight));
  };
}

void register_weighted_astar_planner() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_path_planner({"weighted-astar",
                           "example: weighted A*, f = g + 2h (fewer expansions, paths up to 2x)",
                           weighted_astar_planner(2.0)});
  });
}

}  // namespace courier::examples
