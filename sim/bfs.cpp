#include "sim/bfs.hpp"

#include <algorithm>

namespace courier {

namespace {

// Breadth-first from `source`, stopping once `target` (if any) is labelled.
// Fills dist (-1 = not reached) and, if given, parent (the index a cell was
// first reached from).
void bfs(const Grid& grid, Cell source, const Cell* target, std::vector<int>& dist,
         std::vector<std::size_t>* parent) {
  dist.assign(grid.size(), -1);
  if (parent) parent->assign(grid.size(), 0);
  if (grid.blocked(source)) return;
  std::vector<Cell> queue{source};
  dist[grid.index(source)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    if (target && c == *target) return;
    const int next = dist[grid.index(c)] + 1;
    for (const Cell move : kMoves) {
      const Cell n = c + move;
      if (grid.blocked(n) || dist[grid.index(n)] != -1) continue;
      dist[grid.index(n)] = next;
      if (parent) (*parent)[grid.index(n)] = grid.index(c);
      queue.push_back(n);
    }
  }
}

}  // namespace

std::vector<int> bfs_distances(const Grid& grid, Cell source) {
  std::vector<int> dist;
  bfs(grid, source, nullptr, dist, nullptr);
  return dist;
}

int bfs_distance(const Grid& grid, Cell from, Cell to) {
  if (grid.blocked(from) || grid.blocked(to)) return -1;
  std::vector<int> dist;
  bfs(grid, from, &to, dist, nullptr);
  return dist[grid.index(to)];
}

std::vector<Cell> bfs_path(const Grid& grid, Cell from, Cell to) {
  if (grid.blocked(from) || grid.blocked(to)) return {};
  std::vector<int> dist;
  std::vector<std::size_t> parent;
  bfs(grid, from, &to, dist, &parent);
  if (dist[grid.index(to)] < 0) return {};
  std::vector<Cell> path{to};
  for (std::size_t i = grid.index(to); i != grid.index(from); i = parent[i]) {
    path.push_back(grid.cell(parent[i]));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace courier
