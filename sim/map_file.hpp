// Moving AI benchmark files (Sturtevant, "Benchmarks for Grid-Based
// Pathfinding", IEEE TCIAIG 2012): .map grids and .scen problem lists.
//
// .map: a 4-line header
//     type octile
//     height H
//     width W
//     map
// then H rows of W characters, row 0 at the top. '.', 'G' and 'S' are free;
// every other printable character ('@', 'O', 'T', 'W', ...) is blocked.
// Control characters, spaces and non-ASCII bytes are errors. A '\r' before
// each '\n' is stripped (the street maps use CRLF); blank lines after the
// last row are allowed, anything else there is an error.
//
// .scen: "version 1", then one problem per line, 9 TAB-separated fields:
//     bucket map width height start_x start_y goal_x goal_y optimal_length
// Trap: optimal_length is the OCTILE length (diagonals sqrt 2, no corner
// cutting), not our 4-connected distance; see tests/data/README.md.
//
// Text in, text out: reading and writing files (capped, devices refused,
// atomic) is the tool's job, above sim/. Errors are InputErrors naming the
// file, the line (from 1), the column where one applies, and what was
// expected.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

// `name` is used only in error messages.
Grid parse_map(std::string_view text, const std::string& name);

// The .map text of `grid`, writing '.' for free and '@' for blocked cells:
// parse_map(format_map(g), ...) == g. Precondition: grid is not empty.
std::string format_map(const Grid& grid);

struct ScenProblem {
  int bucket = 0;
  std::string map;  // the map's file name as written in the .scen
  int width = 0;
  int height = 0;
  Cell start;
  Cell goal;
  double optimal_length = 0;  // octile, see above
};

// Every problem of a .scen file, in file order. Start and goal are checked
// to lie inside width x height (not against the map, which is not read).
std::vector<ScenProblem> parse_scen(std::string_view text, const std::string& name);

}  // namespace courier
