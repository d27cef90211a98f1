#include "tools/scenario/scenario_metric.hpp"

#include "sim/landmarks.hpp"

namespace courier {

bool uses_landmark_metric(const Scenario& s) {
  if (s.landmarks) return *s.landmarks > 0;
  return s.world && !s.world->map_file.empty();
}

LegMetric scenario_leg_metric(const Scenario& s, const Grid& grid) {
  if (!uses_landmark_metric(s)) return {};
  return LegMetric(world_landmarks(grid, s.landmarks));
}

}  // namespace courier
