// The calibrated default profile for standard worlds (64 x 64, p = 0.2, the
// default motion model), shipped as scenarios/profiles/standard.yaml and
// compiled into the binary so that it works from any folder.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/tour_profile.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

// The text of scenarios/profiles/standard.yaml as built.
std::string_view default_profile_text();

// Its path profile rescaled to another expansion cost and speed: deliberation
// per cell scales with the cost of an expansion, travel per cell with 1/v.
// `improved_tour`: the profile of legs in 2-opt's improved order (shorter
// legs, more detour and slower fallback per cell), for pr2 and pr3.
scheduling::PathProfile default_path_profile(double expansion_cost, double speed,
                                             bool improved_tour = false);
// The built-in profile file itself (its spread, its domain).
const ProfileFile& default_profile_file();

// Whether `s` is a grid scenario on the kind of world the built-in profile
// was measured on (random, its size and density, the default motion model);
// speed and costs rescale, so they may differ.
bool measured_by_default_profile(const Scenario& s);

// The paper's one-slope fit to the same calibration (its `paper_form`),
// rescaled the same way: the profile the paper's method would plan with.
scheduling::PathProfile default_paper_profile(double expansion_cost, double speed);

// Whether the built-in tables cover `locations` locations (start included).
bool default_tour_calibrated(int locations);
// The range they cover, as "LO..HI", for messages.
std::string default_tour_coverage();

// The default tour profile for `locations` locations (start included) on a
// W x H world (ProfileFile::tour_for): D*(n) from the locations' spanning
// trees when `suffix_trees` holds them, else kappa(n) sqrt(n W H); lambda(n)
// from the calibrated table, t0 = exchange_cost. Throws
// std::invalid_argument outside the calibrated range of n (it never
// extrapolates).
scheduling::TourProfile default_tour_profile(int locations, int width, int height,
                                             double exchange_cost,
                                             std::vector<double> suffix_trees = {});

}  // namespace courier
