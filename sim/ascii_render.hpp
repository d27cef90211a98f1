// ASCII pictures of a grid, for logs, test failures and the stepper.
//
// Legend, later entries drawn over earlier ones:
//   '#' blocked    '.' free     '*' path cell
//   '1'..'9' delivery 0..8 (its index + 1), 'a'..'z' deliveries 9..34,
//   'D' any later delivery      'G' goal     'R' robot
// Each row ends with '\n'; row 0 (the top, y = 0) comes first. Overlay cells
// outside the grid are ignored.
//
// Worked example (3x3, centre blocked, robot at (0,0), path along the top to
// the goal at (2,0), delivery 0 at (2,2)):
//     R*G
//     .#.
//     ..1
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

struct Overlay {
  std::optional<Cell> robot;
  std::vector<Cell> deliveries;
  std::vector<Cell> path;
  std::optional<Cell> goal;
};

std::string render(const Grid& grid, const Overlay& overlay = {});

// Only the window of `width` x `height` cells whose top-left cell is
// `top_left`, for big maps; window cells outside the grid print as ' ', so
// the picture always has `height` rows of `width` characters.
std::string render(const Grid& grid, const Overlay& overlay, Cell top_left, int width, int height);

// The symbol for delivery `index` (0-based) in the legend above.
char delivery_symbol(std::size_t index);

}  // namespace courier
