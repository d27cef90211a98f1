#include "tools/default_profile.hpp"

#include "tools/profile_yaml.hpp"

namespace courier {

scheduling::PathProfile default_path_profile(double expansion_cost, double speed) {
  const ProfileFile file = parse_profile_file(std::string(default_profile_text()),
                                              "scenarios/profiles/standard.yaml (built in)");
  const double cost_scale = expansion_cost / file.expansion_cost.value_or(expansion_cost);
  const double time_scale = file.speed.value_or(speed) / speed;
  std::vector<scheduling::Breakpoint> points;
  for (const auto& p : file.profile.breakpoints())
    points.push_back({p.x * cost_scale, p.y * time_scale});
  return scheduling::PathProfile::piecewise(points);
}

}  // namespace courier
