#include "tools/scenario/tour_distance.hpp"

#include "sim/landmarks.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

TourDistance tour_distance_of(const Scenario& s) {
  if (s.tour_distance) return *s.tour_distance;
  // Chosen by measurement (docs/model.md, "Tours in landmark distance"): on
  // maps, landmark tours, unless the scenario turns landmarks off.
  const bool map = s.world && !s.world->map_file.empty();
  return map && s.landmarks != 0 ? TourDistance::landmark : TourDistance::manhattan;
}

LegMetric tour_metric(TourDistance distance, const Grid& grid, std::optional<int> landmarks) {
  if (distance == TourDistance::manhattan) return LegMetric{};
  return LegMetric(world_landmarks(grid, landmarks));
}

LegMetric scenario_tour_metric(const Scenario& s, const Grid& grid) {
  return tour_metric(tour_distance_of(s), grid, s.landmarks);
}

const char* tour_distance_name(TourDistance distance) {
  return distance == TourDistance::landmark ? "landmark" : "manhattan";
}

}  // namespace courier
