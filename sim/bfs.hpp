// Breadth-first search on the 4-connected grid: exact shortest distances.
//
// The test oracle for A* and the navigator: BFS on unit-cost moves is
// optimal (Moore 1959), and it shares no code with the planners. O(W*H).
// Neighbours are visited in kMoves order, so bfs_path is deterministic.
#pragma once

#include <vector>

#include "sim/grid.hpp"

namespace courier {

// Moves from `source` to each cell (by Grid::index); -1 for blocked or
// unreachable cells. All -1 when `source` itself is blocked or outside.
std::vector<int> bfs_distances(const Grid& grid, Cell source);

// Moves on a shortest path, or -1 if either end is blocked or unreachable.
int bfs_distance(const Grid& grid, Cell from, Cell to);

// A shortest path from `from` to `to`, both ends included ({from} when they
// are equal); empty when unreachable or either end is blocked.
std::vector<Cell> bfs_path(const Grid& grid, Cell from, Cell to);

}  // namespace courier
