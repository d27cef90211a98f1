#include "sim/grid.hpp"

#include <algorithm>
#include <cassert>

namespace courier {

Grid::Grid(int width, int height)
    : width_(width), height_(height), blocked_(static_cast<std::size_t>(width) * height, 0) {
  assert(width > 0 && height > 0);
}

void Grid::set_blocked(Cell c, bool blocked) {
  assert(in_bounds(c));
  blocked_[index(c)] = blocked ? 1 : 0;
}

std::size_t Grid::free_count() const {
  return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 0));
}

}  // namespace courier
