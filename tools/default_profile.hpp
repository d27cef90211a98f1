// The calibrated default profile for standard worlds (64 x 64, p = 0.2, the
// default motion model), shipped as scenarios/profiles/standard.yaml and
// compiled into the binary so that it works from any folder.
#pragma once

#include <string_view>

#include "scheduling/path_profile.hpp"

namespace courier {

// The text of scenarios/profiles/standard.yaml as built.
std::string_view default_profile_text();

// Its path profile rescaled to another expansion cost and speed: deliberation
// per cell scales with the cost of an expansion, travel per cell with 1/v.
scheduling::PathProfile default_path_profile(double expansion_cost, double speed);

}  // namespace courier
