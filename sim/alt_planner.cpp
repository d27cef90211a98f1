#include "sim/alt_planner.hpp"

#include <stdexcept>
#include <utility>

namespace courier {
namespace {

std::shared_ptr<const Landmarks> table_for(const GridEnvironment& env) {
  if (env.landmarks()) return env.landmarks();
  return world_landmarks(env.grid(), std::nullopt);
}

const Landmarks& checked(const std::shared_ptr<const Landmarks>& table) {
  if (!table) throw std::invalid_argument("alt: no landmark table");
  return *table;
}

}  // namespace

AltAStar::AltAStar(const GridEnvironment& env, Cell from, Cell to)
    : AltAStar(env, table_for(env), from, to) {}

AltAStar::AltAStar(const GridEnvironment& env, std::shared_ptr<const Landmarks> table, Cell from,
                   Cell to)
    : table_(std::move(table)),
      env_(std::make_unique<AltEnvironment>(env, checked(table_))),
      search_(*env_, from, to) {}

PathPlanner alt_planner() {
  return [](const GridEnvironment& env, Cell from, Cell to) -> std::unique_ptr<PathSearch> {
    return std::make_unique<AnytimePathSearch<AltAStar>>(AltAStar(env, from, to));
  };
}

}  // namespace courier
