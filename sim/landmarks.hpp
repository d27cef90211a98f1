// Landmarks: exact BFS distances from k landmark cells, the table behind the
// landmark lower bound (differential heuristics, Sturtevant et al., IJCAI
// 2009; ALT, Goldberg & Harrelson, SODA 2005).
//
// The map is known before any delivery, so the table is offline work: built
// once per grid, never simulated deliberation. For free cells a, b of the
// landmarks' component, with D_i the moves from landmark i,
//
//     lower_bound(a, b) = max(Manhattan(a, b), max_i |D_i(a) - D_i(b)|)
//
// is admissible (the triangle inequality on true distances) and consistent
// (each term changes by at most 1 between 4-neighbours), so A* with it stays
// optimal and expands no state twice. Elsewhere it is Manhattan.
//
// Selection (farthest point, deterministic): the landmarks lie in the
// largest 4-connected component (ties: the one whose first cell comes first
// in row-major order, as world placement breaks them); from its first free
// cell in row-major order (the seed), the first landmark is the cell
// farthest by BFS; each next one maximises the least BFS distance to those
// chosen. Ties: the smallest row-major index. A component of fewer cells
// than asked gets one landmark per cell.
//
// Layout: cell-major, the k distances of a cell contiguous (row-major cell
// index * k), so one bound reads two short runs. Distances are uint16_t when
// twice the seed's eccentricity (a bound on every distance in the
// component) fits below the sentinel, else uint32_t; cells outside the
// component (and blocked cells) hold the sentinel in every column and get
// Manhattan. Memory: width * height * k * 2 (or 4) bytes: 32 MiB for 64
// landmarks on 512 x 512, 32 MiB per landmark on 4096 x 4096.
//
// Build cost: one flood of the grid for the components, one BFS from the
// seed and one per landmark, each O(W * H), and a pass per landmark for the
// farthest-point choice: about 210 ms of CPU for 64 landmarks on a 512 x
// 512 map (16: about 70 ms). Beyond the table it needs a byte per cell (the
// grid with a blocked border), a bit per cell, the BFS frontier and up to 8
// columns searched apart before they are stored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

inline constexpr int kMaxLandmarks = 64;
// `planner: alt` without `planning.landmarks`: this many, fewer when the
// table would exceed kDefaultLandmarkBytes (2 on a 4096 x 4096 world).
inline constexpr int kDefaultLandmarks = 64;
inline constexpr std::size_t kDefaultLandmarkBytes = std::size_t{64} << 20;
// A count given explicitly is capped where its table would exceed this.
inline constexpr std::size_t kMaxLandmarkBytes = std::size_t{1} << 30;

class Landmarks {
 public:
  // Up to `count` landmarks (clamped to [0, kMaxLandmarks]), fewer when the
  // table would exceed `max_bytes` or the component has fewer cells.
  explicit Landmarks(const Grid& grid, int count, std::size_t max_bytes = kMaxLandmarkBytes);

  int count() const { return count_; }
  const std::vector<Cell>& cells() const { return cells_; }  // in selection order
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t bytes_per_distance() const { return wide_distances_ ? 4 : 2; }
  std::size_t memory_bytes() const;  // the table and the landmark list

  // D_i(c): moves from landmark i to c; -1 when c is blocked, outside the
  // grid or not in the landmarks' component.
  int distance(int i, Cell c) const;

  // The bound above. Precondition: a and b lie inside the grid.
  int lower_bound(Cell a, Cell b) const {
    const std::size_t ia = index(a), ib = index(b);
    return wide_distances_ ? bound(wide_, ia, ib, manhattan(a, b))
                           : bound(narrow_, ia, ib, manhattan(a, b));
  }

 private:
  std::size_t index(Cell c) const {
    return (static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
            static_cast<std::size_t>(c.x)) *
           static_cast<std::size_t>(count_);
  }
  // A cell outside the component has the sentinel in every column, so
  // column 0 decides for all.
  template <class T>
  int bound(const std::vector<T>& table, std::size_t ia, std::size_t ib, int best) const {
    if (count_ == 0) return best;
    const T* da = table.data() + ia;
    const T* db = table.data() + ib;
    if (da[0] == static_cast<T>(-1) || db[0] == static_cast<T>(-1)) return best;
    for (int i = 0; i < count_; ++i) {
      const int d = static_cast<int>(da[i] > db[i] ? da[i] - db[i] : db[i] - da[i]);
      best = d > best ? d : best;
    }
    return best;
  }
  int width_ = 0;
  int height_ = 0;
  int count_ = 0;
  std::vector<Cell> cells_;
  bool wide_distances_ = false;        // the table is wide_, else narrow_
  std::vector<std::uint16_t> narrow_;  // sentinel 0xFFFF
  std::vector<std::uint32_t> wide_;    // sentinel 0xFFFFFFFF
};

// The most landmarks whose table fits in `bytes` on `grid` (at most
// kMaxLandmarks; the component's size does not count). Runs the flood and
// the seed's BFS to learn the distance width.
int landmarks_for_budget(const Grid& grid, std::size_t bytes);

// The table for a grid equal to `grid` (same size, same free cells), shared:
// built once and handed to every caller while any holds it, and the most
// recently used tables are kept for later callers up to 64 MiB in all (so
// the runs of a comparison on one map share one). Looking up costs one pass
// over the grid. Thread-safe; two threads asking at once for a table not
// yet built may both build it (the same table), and one copy is kept.
std::shared_ptr<const Landmarks> shared_landmarks(const Grid& grid, int count,
                                                  std::size_t max_bytes = kMaxLandmarkBytes);

// The table a world's planner gets (`planning.landmarks`): `count`
// landmarks when given (0: none, a null table), else kDefaultLandmarks
// within kDefaultLandmarkBytes; shared as above.
std::shared_ptr<const Landmarks> world_landmarks(const Grid& grid, std::optional<int> count);

}  // namespace courier
