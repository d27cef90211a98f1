#include "tools/scenario/default_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/scenario/profile_yaml.hpp"

namespace courier {

namespace {

// Parsed once (thread-safe initialisation): a small run asks for it a dozen
// times, and parsing was most of its time.
const ProfileFile& builtin() {
  static const ProfileFile file = parse_profile_file(std::string(default_profile_text()),
                                                     "scenarios/profiles/standard.yaml (built in)");
  return file;
}

}  // namespace

bool default_tour_calibrated(int locations) {
  const auto& kappa = builtin().kappa;
  return !kappa.empty() && locations >= kappa.front().first && locations <= kappa.back().first &&
         scheduling::TourProfile(1, builtin().lambda, 1)
             .calibrated_for(static_cast<std::size_t>(locations));
}

std::string default_tour_coverage() {
  const auto& kappa = builtin().kappa;
  if (kappa.empty()) return "none";
  return std::to_string(kappa.front().first) + ".." + std::to_string(kappa.back().first);
}

scheduling::TourProfile default_tour_profile(int locations, int width, int height,
                                             double exchange_cost,
                                             std::vector<double> suffix_trees) {
  const ProfileFile& file = builtin();
  const auto& kappa = file.kappa;
  std::optional<scheduling::TourProfile> tour;
  if (default_tour_calibrated(locations))
    tour = file.tour_for(locations, exchange_cost, {width, height, std::move(suffix_trees)});
  if (!tour)
    throw std::invalid_argument(
        "no calibrated optimal tour length for " + std::to_string(locations) + " locations" +
        (kappa.empty() ? std::string()
                       : ": calibrated for " + std::to_string(kappa.front().first) + ".." +
                             std::to_string(kappa.back().first)) +
        "; give a tour_profile");
  return *tour;
}

scheduling::PathProfile default_path_profile(double expansion_cost, double speed,
                                             bool improved_tour) {
  return builtin().path_profile(expansion_cost, speed, improved_tour);
}

const ProfileFile& default_profile_file() { return builtin(); }

bool measured_by_default_profile(const Scenario& s) {
  if (s.abstract() || !s.world->map_file.empty()) return false;
  const ProfileFile::Domain& d = builtin().domain;
  const MotionModel standard;
  // Measured with A* and Manhattan tours: another planner, or tours in
  // landmark distance (tour_distance.hpp), get their own calibration.
  return s.planner == "astar" && tour_distance_of(s) == TourDistance::manhattan &&
         s.world->width == d.width && s.world->height == d.height &&
         s.world->obstacle_density == d.density &&
         s.motion.unplanned_speed_factor == standard.unplanned_speed_factor &&
         s.motion.wall_following_speed_factor == standard.wall_following_speed_factor;
}

}  // namespace courier

namespace courier {

scheduling::PathProfile default_paper_profile(double expansion_cost, double speed) {
  const ProfileFile& file = builtin();
  if (!file.paper_form || !file.paper_form->paper_parameters())
    throw std::invalid_argument("the built-in profile records no paper_form");
  const auto& p = *file.paper_form->paper_parameters();
  const double cost_scale = expansion_cost / file.expansion_cost.value_or(expansion_cost);
  return scheduling::PathProfile::paper(p.a, p.b, p.tau_pt * cost_scale, speed);
}

}  // namespace courier
