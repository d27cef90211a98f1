// Worked example: a user's path profile given to the schedulers, from a
// function (scheduling/sampled_profile.hpp) or from a file (what `courier
// calibrate --out` writes, or the `profile:` forms of scenarios/README.md;
// tools/scenario/profile_yaml.hpp reads it). Either goes where the
// schedulers take a profile: scheduling::make_schedule(name, profile, ...),
// or Scenario::profile for plan/run/compare.
//
// The function here is an exponential approach from unplanned to planned
// travel, y(x) = (a + (b - a) e^{-x / tau}) / v seconds per cell after x
// seconds of deliberation per cell: convex and falling, like the measured
// curve but with no kinks. Sampled at x = 0, tau/4, ..., 6 tau.
#pragma once

#include <string>

#include "scheduling/path_profile.hpp"

namespace courier::examples {

// a <= b: fully planned and unplanned travel in units of d / v; tau > 0.
scheduling::PathProfile exponential_profile(double a, double b, double tau, double speed = 1.0);

// The path profile of a profile file (`profile:`), read through tools/io.
scheduling::PathProfile profile_from_file(const std::string& path);

}  // namespace courier::examples
