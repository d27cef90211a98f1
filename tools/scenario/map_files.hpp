// Moving AI files on disk: .map grids and .scen problem lists, read through
// tools/io (capped at kMaxMapBytes, devices refused) and parsed by
// sim/map_file.hpp; maps written whole or not at all.
#pragma once

#include <string>
#include <vector>

#include "sim/grid.hpp"
#include "sim/map_file.hpp"

namespace courier {

Grid load_map(const std::string& path);
std::vector<ScenProblem> load_scen(const std::string& path);
// Throws InputError when the file cannot be written.
void save_map(const Grid& grid, const std::string& path);

}  // namespace courier
