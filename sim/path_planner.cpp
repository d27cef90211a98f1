#include "sim/path_planner.hpp"

#include <deque>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>

#include "sim/alt_planner.hpp"

namespace courier {
namespace {

struct Registry {
  Registry() {
    planners.push_back({"astar",
                        "anytime A*, Manhattan heuristic, ties toward larger g (the default)",
                        astar_planner()});
    planners.push_back({"alt",
                        "A* with the landmark lower bound (planning.landmarks, default 16): "
                        "optimal paths, fewer expansions",
                        alt_planner(), /*landmarks=*/true});
  }
  std::shared_mutex mutex;
  std::deque<NamedPathPlanner> planners;  // a deque never moves its elements
};

Registry& registry() {
  static Registry r;
  return r;
}

bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
          c == '_' || c == '.'))
      return false;
  return true;
}

}  // namespace

PathPlanner astar_planner() {
  return [](const GridEnvironment& env, Cell from, Cell to) -> std::unique_ptr<PathSearch> {
    return std::make_unique<AnytimePathSearch<GridAStar>>(GridAStar(env, from, to));
  };
}

void register_path_planner(NamedPathPlanner planner) {
  if (!valid_name(planner.name))
    throw std::invalid_argument("planner name '" + planner.name +
                                "' must be letters, digits, '-', '_' or '.'");
  if (planner.help.find('\n') != std::string::npos)
    throw std::invalid_argument("planner " + planner.name + ": the help must be one line");
  if (!planner.make) throw std::invalid_argument("planner " + planner.name + " has no `make`");
  Registry& r = registry();
  const std::unique_lock lock(r.mutex);
  for (const NamedPathPlanner& p : r.planners)
    if (p.name == planner.name)
      throw std::invalid_argument("a planner named '" + planner.name + "' exists already");
  r.planners.push_back(std::move(planner));
}

const NamedPathPlanner* find_path_planner(std::string_view name) {
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const NamedPathPlanner& p : r.planners)
    if (p.name == name) return &p;
  return nullptr;
}

std::string path_planner_list() {
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  std::string names;
  for (const NamedPathPlanner& p : r.planners) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

}  // namespace courier
