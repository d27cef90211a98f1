// The leg spread as the tools name it. The sample and the closed loop's
// statistics over it live in scheduling/ (scheduling/leg_spread.hpp, and
// scheduling/search_outlook.hpp, scheduling/incomplete_profile.hpp,
// scheduling/expected_use.hpp, whose functions are found by argument);
// tools/scenario/profile_yaml.hpp reads and writes it in profile files as
// `spread`, and calibration measures it (tools/experiments/calibration.hpp).
#pragma once

#include "scheduling/expected_use.hpp"
#include "scheduling/incomplete_profile.hpp"
#include "scheduling/leg_spread.hpp"
#include "scheduling/search_outlook.hpp"

namespace courier {

using scheduling::LegSpread;

}  // namespace courier
