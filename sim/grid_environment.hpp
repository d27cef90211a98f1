// GridEnvironment: the gridworld as an A* environment (planners/astar.hpp).
//
// 4-connected, unit move cost, Manhattan heuristic (admissible and
// consistent for 4-connected unit moves, so A* paths are optimal).
// Successors come in kMoves order (east, south, west, north), which together
// with A*'s total tie order makes every path deterministic.
//
// Ids number cells in 16 x 16 tiles, tile by tile in row-major order and
// row-major inside a tile, so that one tile is one page of A*'s node store
// and a search touching a region of the map touches few pages:
//
//     tile (tx, ty) = (x / 16, y / 16)
//     id = ((ty * 2^row_bits + tx) * 16 + y % 16) * 16 + x % 16
//
// where 2^row_bits >= W / 16 is the tile row rounded up to a power of two,
// so that ids and cells convert with shifts, no division (ids past the
// right edge are simply never used).
//
// The environment keeps its own copy of which cells are free, one bit per
// id (so 2 MiB for a 4096 x 4096 world, shared by all its searches): a
// cell's four neighbours then lie in one or two cache lines, where the
// row-major grid spreads them over three rows.
//
// It may carry the world's landmark table (sim/landmarks.hpp), offline work
// built once per grid and shared by every search of the world: the planners
// that use one read it here (sim/alt_planner.hpp); A* ignores it.
//
// Trap: built from the grid at construction; if the grid changes later,
// build a new environment. It also keeps a pointer to the grid (grid()).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "planners/astar.hpp"
#include "sim/grid.hpp"
#include "sim/landmarks.hpp"

namespace courier {

class GridEnvironment {
 public:
  using State = Cell;
  using Cost = std::int32_t;
  static constexpr int kTileBits = 4;  // 16 x 16 tiles: 256 ids, one A* node page
  static constexpr int kTileSide = 1 << kTileBits;

  explicit GridEnvironment(const Grid& grid)
      : grid_(&grid),
        tiles_x_((grid.width() + kTileSide - 1) / kTileSide),
        tiles_y_((grid.height() + kTileSide - 1) / kTileSide),
        row_bits_(std::bit_width(static_cast<unsigned>(tiles_x_ - 1))),
        free_((id_count() + 63) / 64, 0) {
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.free({x, y})) {
          const std::size_t i = id({x, y});
          free_[i / 64] |= std::uint64_t{1} << (i % 64);
        }
      }
    }
  }

  const Grid& grid() const { return *grid_; }

  // The landmark table, or null. `table` must have been built from this
  // grid (checked: its size); attach before any search starts.
  const std::shared_ptr<const Landmarks>& landmarks() const { return landmarks_; }
  void attach_landmarks(std::shared_ptr<const Landmarks> table) {
    if (table && (table->width() != grid_->width() || table->height() != grid_->height()))
      throw std::invalid_argument("a landmark table for another grid");
    landmarks_ = std::move(table);
  }

  // A free cell inside the grid (the padding of edge tiles is never free).
  bool valid(Cell c) const {
    if (c.x < 0 || c.y < 0 || c.x >= tiles_x_ * kTileSide || c.y >= tiles_y_ * kTileSide) {
      return false;
    }
    const std::size_t i = id(c);
    return (free_[i / 64] >> (i % 64) & 1) != 0;
  }

  std::size_t id_count() const {
    return static_cast<std::size_t>(tiles_y_) << (row_bits_ + 2 * kTileBits);
  }
  // Precondition: grid().in_bounds(c).
  std::size_t id(Cell c) const {
    const auto tile = static_cast<std::size_t>(c.y >> kTileBits) << row_bits_ |
                      static_cast<std::size_t>(c.x >> kTileBits);
    return tile << (2 * kTileBits) |
           static_cast<std::size_t>((c.y & (kTileSide - 1)) << kTileBits | (c.x & (kTileSide - 1)));
  }
  Cell state(std::size_t id) const {
    const auto tile = id >> (2 * kTileBits);
    const auto tx = static_cast<int>(tile & ((std::size_t{1} << row_bits_) - 1));
    const auto ty = static_cast<int>(tile >> row_bits_);
    return {tx << kTileBits | static_cast<int>(id & (kTileSide - 1)),
            ty << kTileBits | static_cast<int>((id >> kTileBits) & (kTileSide - 1))};
  }

  Cost heuristic(Cell c, Cell goal) const { return manhattan(c, goal); }

  template <class Visit>
  void for_each_successor(Cell c, Visit&& visit) const {
    for (const Cell move : kMoves) {
      const Cell next = c + move;
      if (valid(next)) visit(next, Cost{1});
    }
  }

 private:
  const Grid* grid_;
  int tiles_x_;
  int tiles_y_;
  int row_bits_;                     // log2 of the tile row's id stride, in tiles
  std::vector<std::uint64_t> free_;  // bit id % 64 of word id / 64: cell id is free
  std::shared_ptr<const Landmarks> landmarks_;
};

static_assert(AStarEnvironment<GridEnvironment>);
static_assert(std::size_t{1} << (2 * GridEnvironment::kTileBits) == kAStarPageIds);

// The courier's path planner: A* on the grid; best_path() gives cells.
using GridAStar = AStar<GridEnvironment>;

}  // namespace courier
