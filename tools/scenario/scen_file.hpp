// The start and the deliveries of a grid scenario taken from a Moving AI
// .scen file (format in sim/map_file.hpp):
//
//     world: {map: maps/arena.map}
//     deliveries: {scen: maps/arena.map.scen, first: 10, count: 12}
//
// Rows are counted from 0, the first after the version line (blank lines
// are not rows). The robot starts at row `first`'s start; the deliveries
// are the goals of rows first .. first + count - 1, in that order. Why
// goals only: a .scen is a list of point-to-point problems whose goals are
// spread over the map as the benchmark's authors chose, which is what a
// courier's stops need.
//
// Everything is checked here, on the map itself, when the scenario is read,
// so that each error names both the scenario's line of `scen` and the
// .scen's line: every row used names the world's map (by file name) and its
// width and height, and its cells are free, distinct and in one component.
#pragma once

#include <string>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

// Where the scenario names the .scen, for messages.
struct ScenWhere {
  std::string scenario;
  int line = 0, column = 0;
};

struct ScenCells {
  Cell start;
  std::vector<Cell> deliveries;
};

// The cells of rows first .. first + count - 1 of `file` (resolved already)
// on `map` (the world's, read from `map_file`). Throws InputError located at
// `where`: a .scen missing or malformed (naming its file and line), rows past
// its end, a row of another map or size, a cell blocked, repeated or
// unreachable from the start (naming the .scen's line).
ScenCells read_scen_cells(const std::string& file, long long first, long long count,
                          const Grid& map, const std::string& map_file, const ScenWhere& where);

}  // namespace courier
