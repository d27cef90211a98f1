// The WORLD argument of `courier path`: a Moving AI .map file, or a grid
// scenario whose world is built from its seed.
#pragma once

#include <string>

#include "sim/grid.hpp"

namespace courier {

// Files ending in .map are read as Moving AI maps; anything else as a
// scenario. Throws InputError on bad files and on abstract scenarios.
Grid load_world_grid(const std::string& path);

// Parses "X,Y" (as in --from 3,4); throws InputError naming `option`.
Cell parse_cell_option(const std::string& text, const std::string& option);

}  // namespace courier
