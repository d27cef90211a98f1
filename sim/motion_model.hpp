// MotionModel: how the robot moves where it has no planned path.
//
// A world parameter, measured by calibration: without a plan the robot
// senses as it goes (sim/navigator.hpp), so it moves more slowly than along
// a planned path (1 / v per cell).
#pragma once

#include <cstddef>

namespace courier {

// Each unplanned cell takes 1 / (v * factor)
// seconds instead of a planned cell's 1 / v. Default: chosen so that on
// standard worlds (64 x 64, p = 0.2, random reachable pairs) the fallback's
// mean time ratio, travel time / (d / v), is the paper's b = 3: the default
// navigator's mean path is 1.34 d (20,000 pairs), so factor = 1.34 / 3
// (speed v / 2.24); tests/sim/navigator_test.cpp checks the ratio.
// Trap: a cost per turn would also slow planned paths, whose time ratio must
// stay the paper's a = 1.07; a slower speed only where unplanned does not.
struct MotionModel {
  double unplanned_speed_factor = 0.4465;  // unplanned speed = factor * v
  // Extra slowdown while wall following (1: none).
  double wall_following_speed_factor = 1.0;

  // Seconds for `steps` unplanned cells of which `wall_steps` were wall
  // following, at speed v. Preconditions: wall_steps <= steps, v > 0.
  double unplanned_time(std::size_t steps, std::size_t wall_steps, double v) const {
    const double greedy = static_cast<double>(steps - wall_steps);
    const double wall = static_cast<double>(wall_steps);
    return (greedy + wall / wall_following_speed_factor) / (v * unplanned_speed_factor);
  }
};

}  // namespace courier
