// The gridworld's cells: W x H, each free or blocked, 4-connected moves.
//
// Coordinates follow the Moving AI convention: x is the column, y the row,
// both from 0 at the top left. Anything outside the grid counts as blocked,
// so callers never need a separate bounds check before asking `free()`.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace courier {

struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

// d_ij of the paper: the Manhattan (4-connected, obstacle-free) distance.
constexpr int manhattan(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

// The four moves, in a fixed order (east, south, west, north) that every
// deterministic tie-break in the project relies on.
inline constexpr std::array<Cell, 4> kMoves{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

constexpr Cell operator+(Cell a, Cell b) { return {a.x + b.x, a.y + b.y}; }

// Limits for grids built from user input (map files, scenarios): loaders
// reject larger sizes with an InputError instead of attempting the
// allocation. 2^26 cells (64 MiB of cells) is 256 times the largest Moving
// AI benchmark map we ship (512 x 512).
inline constexpr int kMaxGridSide = 65536;
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 26;

class Grid {
 public:
  Grid() = default;
  // An all-free grid. Preconditions: width, height > 0.
  Grid(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return blocked_.size(); }

  bool in_bounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool blocked(Cell c) const { return !in_bounds(c) || blocked_[index(c)] != 0; }
  bool free(Cell c) const { return !blocked(c); }
  void set_blocked(Cell c, bool blocked);  // precondition: in_bounds(c)

  // Row-major dense index, and back. Precondition: in_bounds(c).
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  Cell cell(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(width_)),
            static_cast<int>(index / static_cast<std::size_t>(width_))};
  }

  std::size_t free_count() const;

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
};

}  // namespace courier
