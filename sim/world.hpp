// World: one courier problem instance, a grid with a start and deliveries.
//
// Invariant (when built by place_locations / random_world): start and every
// delivery are distinct free cells of one 4-connected component, so every
// leg of every tour is reachable. Worlds built by hand need not satisfy it.
#pragma once

#include <vector>

#include "sim/grid.hpp"

namespace courier {

struct World {
  Grid grid;
  Cell start;
  std::vector<Cell> deliveries;  // l_1 .. l_k in their initial (random) order
};

}  // namespace courier
