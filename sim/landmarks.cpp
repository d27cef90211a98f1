#include "sim/landmarks.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <mutex>
#include <span>
#include <utility>

namespace courier {
namespace {

// The grid with a blocked border, one byte per cell: neighbours are index
// offsets, no bounds checks. Padded index p = (y + 1) * (W + 2) + x + 1
// goes with row-major index i = y * W + x; a move shifts p by one of
// `padded_step` and i by the matching `step`.
struct PaddedGrid {
  explicit PaddedGrid(const Grid& grid)
      : width(grid.width()),
        stride(static_cast<std::size_t>(grid.width()) + 2),
        free((stride * (static_cast<std::size_t>(grid.height()) + 2)), 0) {
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) free[padded({x, y})] = grid.free({x, y}) ? 1 : 0;
    const auto w = static_cast<std::ptrdiff_t>(width), s = static_cast<std::ptrdiff_t>(stride);
    padded_step = {1, s, -1, -s};  // kMoves' order: east, south, west, north
    step = {1, w, -1, -w};
  }
  std::size_t padded(Cell c) const {
    return (static_cast<std::size_t>(c.y) + 1) * stride + static_cast<std::size_t>(c.x) + 1;
  }
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(c.x);
  }
  int width;
  std::size_t stride;
  std::vector<std::uint8_t> free;
  std::array<std::ptrdiff_t, 4> padded_step{}, step{};
};

// A FIFO of BFS entries holding only the frontier: a ring buffer that
// doubles when full.
struct Entry {
  std::size_t padded, index;
  int distance;
};

class Frontier {
 public:
  bool empty() const { return size_ == 0; }
  void push(Entry e) {
    if (size_ == ring_.size()) grow();
    ring_[(head_ + size_) & (ring_.size() - 1)] = e;
    ++size_;
  }
  Entry pop() {
    const Entry e = ring_[head_];
    head_ = (head_ + 1) & (ring_.size() - 1);
    --size_;
    return e;
  }

 private:
  void grow() {
    std::vector<Entry> bigger(std::max<std::size_t>(1024, 2 * ring_.size()));
    for (std::size_t k = 0; k < size_; ++k) bigger[k] = ring_[(head_ + k) & (ring_.size() - 1)];
    ring_ = std::move(bigger);
    head_ = 0;
  }
  std::vector<Entry> ring_;
  std::size_t head_ = 0, size_ = 0;
};

// Breadth-first from the free cell `source`: claim(index, distance) is
// asked once per free neighbour of each reached cell; it returns false for
// a cell reached already, else records it and returns true (once per cell,
// with its BFS distance).
template <class Claim>
void breadth_first(const PaddedGrid& g, Cell source, Claim&& claim) {
  Frontier frontier;
  const Entry first{g.padded(source), g.index(source), 0};
  if (!claim(first.index, 0)) return;
  frontier.push(first);
  while (!frontier.empty()) {
    const Entry e = frontier.pop();
    for (std::size_t m = 0; m < 4; ++m) {
      const Entry n{e.padded + static_cast<std::size_t>(g.padded_step[m]),
                    e.index + static_cast<std::size_t>(g.step[m]), e.distance + 1};
      if (g.free[n.padded] && claim(n.index, n.distance)) frontier.push(n);
    }
  }
}

// The largest 4-connected component: its first cell in row-major order and
// its size (ties: the component found first, as world placement breaks them).
struct Component {
  Cell first;
  std::size_t size = 0;
};

Component largest_component_of(const Grid& grid, const PaddedGrid& g) {
  std::vector<bool> seen(grid.size(), false);
  Component best;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Cell first{x, y};
      if (grid.blocked(first) || seen[g.index(first)]) continue;
      std::size_t size = 0;
      breadth_first(g, first, [&](std::size_t i, int) {
        if (seen[i]) return false;
        seen[i] = true;
        ++size;
        return true;
      });
      if (size > best.size) best = {first, size};
    }
  }
  return best;
}

// The free cell farthest from `source` by BFS (ties: smallest row-major
// index) and its distance, the source's eccentricity.
struct Farthest {
  Cell cell;
  int distance = 0;
};

Farthest farthest_from(const Grid& grid, const PaddedGrid& g, Cell source) {
  std::vector<bool> seen(grid.size(), false);
  std::size_t best = g.index(source);
  int best_distance = 0;
  breadth_first(g, source, [&](std::size_t i, int d) {
    if (seen[i]) return false;
    seen[i] = true;
    if (d > best_distance || (d == best_distance && i < best)) best_distance = d, best = i;
    return true;
  });
  return {grid.cell(best), best_distance};
}

// BFS from `source` into `column` (a distance per row-major cell; the
// sentinel where unreached).
template <class T>
void bfs_column(const PaddedGrid& g, Cell source, std::span<T> column) {
  constexpr T kNone = static_cast<T>(-1);
  std::fill(column.begin(), column.end(), kNone);
  breadth_first(g, source, [&](std::size_t i, int d) {
    if (column[i] != kNone) return false;
    column[i] = static_cast<T>(d);
    return true;
  });
}

// Folds `column` into `least` (each cell's least distance to the landmarks
// so far) and returns the component's cell where that is largest (ties:
// smallest index), as a row-major index: the next landmark.
template <class T>
std::size_t farthest_from_chosen(std::span<const T> column, std::vector<T>& least) {
  constexpr T kNone = static_cast<T>(-1);
  std::size_t best = 0;
  T best_distance = 0;
  for (std::size_t c = 0; c < column.size(); ++c) {
    if (column[c] == kNone) continue;
    least[c] = std::min(least[c], column[c]);
    if (least[c] > best_distance) best_distance = least[c], best = c;
  }
  return best;
}

// The table of k landmarks from `first` on: each column one BFS, each next
// landmark the farthest from those before. Returns the landmarks. Columns
// are searched apart and stored in batches of 8 (for k >= 16): written one
// at a time, each would touch every cache line of the cell-major table.
template <class T>
std::vector<Cell> build_table(const Grid& grid, const PaddedGrid& g, Cell first, std::size_t k,
                              std::vector<T>& table) {
  const std::size_t n = grid.size();
  const std::size_t batch = k >= 16 ? 8 : 1;
  table.resize(n * k);
  std::vector<T> columns(batch * n), least(n, static_cast<T>(-1));
  std::vector<Cell> cells;
  Cell next = first;
  for (std::size_t i = 0; i < k; ++i) {
    cells.push_back(next);
    const std::span<T> column(columns.data() + (i % batch) * n, n);
    bfs_column(g, next, column);
    next = grid.cell(farthest_from_chosen<T>(column, least));
    if ((i + 1) % batch != 0 && i + 1 != k) continue;
    const std::size_t from = i - i % batch, count = i % batch + 1;
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t j = 0; j < count; ++j) table[c * k + from + j] = columns[j * n + c];
  }
  return cells;
}

std::size_t distance_width(const Farthest& from_seed) {
  // Every distance in the component is at most twice the seed's eccentricity.
  return 2 * static_cast<long long>(from_seed.distance) < 0xFFFF ? 2 : 4;
}

}  // namespace

Landmarks::Landmarks(const Grid& grid, int count, std::size_t max_bytes)
    : width_(grid.width()), height_(grid.height()) {
  count = std::clamp(count, 0, kMaxLandmarks);
  if (count == 0 || grid.size() == 0) return;
  const PaddedGrid padded(grid);
  const Component component = largest_component_of(grid, padded);
  if (component.size == 0) return;
  const Farthest first = farthest_from(grid, padded, component.first);
  const std::size_t width = distance_width(first);
  wide_distances_ = width == 4;
  count_ = static_cast<int>(std::min(
      {static_cast<std::size_t>(count), component.size, max_bytes / (grid.size() * width)}));
  const auto k = static_cast<std::size_t>(count_);
  if (k == 0) return;
  cells_ = wide_distances_ ? build_table(grid, padded, first.cell, k, wide_)
                           : build_table(grid, padded, first.cell, k, narrow_);
}

std::size_t Landmarks::memory_bytes() const {
  return narrow_.capacity() * sizeof(std::uint16_t) + wide_.capacity() * sizeof(std::uint32_t) +
         cells_.capacity() * sizeof(Cell);
}

int Landmarks::distance(int i, Cell c) const {
  if (i < 0 || i >= count_ || c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return -1;
  const std::size_t at = index(c) + static_cast<std::size_t>(i);
  if (wide_distances_) return wide_[at] == 0xFFFFFFFFu ? -1 : static_cast<int>(wide_[at]);
  return narrow_[at] == 0xFFFFu ? -1 : static_cast<int>(narrow_[at]);
}

int landmarks_for_budget(const Grid& grid, std::size_t bytes) {
  if (grid.size() == 0) return kMaxLandmarks;
  const PaddedGrid padded(grid);
  const Component component = largest_component_of(grid, padded);
  const std::size_t width =
      component.size == 0 ? 2 : distance_width(farthest_from(grid, padded, component.first));
  return static_cast<int>(
      std::min(static_cast<std::size_t>(kMaxLandmarks), bytes / (grid.size() * width)));
}

namespace {

// What makes two grids the same for a table: the size and the free cells.
struct GridKey {
  int width = 0;
  int height = 0;
  std::vector<std::uint64_t> free;  // bit i % 64 of word i / 64: row-major cell i is free
  friend bool operator==(const GridKey&, const GridKey&) = default;
};

GridKey key_of(const Grid& grid) {
  GridKey key{grid.width(), grid.height(), std::vector<std::uint64_t>((grid.size() + 63) / 64, 0)};
  std::size_t i = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x, ++i)
      if (grid.free({x, y})) key.free[i / 64] |= std::uint64_t{1} << (i % 64);
  return key;
}

constexpr std::size_t kKeptBytes = std::size_t{64} << 20;

struct Cache {
  struct Entry {
    GridKey grid;
    int count;
    std::size_t max_bytes;
    std::weak_ptr<const Landmarks> table;
  };
  std::mutex mutex;
  std::vector<Entry> entries;                         // tables held somewhere, maybe expired
  std::deque<std::shared_ptr<const Landmarks>> kept;  // most recently used first

  // Under the lock: the live table for the key, or null.
  std::shared_ptr<const Landmarks> find(const GridKey& grid, int count, std::size_t max_bytes) {
    for (const Entry& e : entries)
      if (e.count == count && e.max_bytes == max_bytes && e.grid == grid)
        if (auto table = e.table.lock()) return table;
    return nullptr;
  }
  // Under the lock: `table` becomes the most recently used one kept.
  void keep(const std::shared_ptr<const Landmarks>& table) {
    std::erase(kept, table);
    kept.push_front(table);
    std::size_t bytes = 0;
    for (auto it = kept.begin(); it != kept.end(); ++it) {
      bytes += (*it)->memory_bytes();
      if (bytes > kKeptBytes) {
        kept.erase(it, kept.end());
        break;
      }
    }
    std::erase_if(entries, [](const Entry& e) { return e.table.expired(); });
  }
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

std::shared_ptr<const Landmarks> shared_landmarks(const Grid& grid, int count,
                                                  std::size_t max_bytes) {
  count = std::clamp(count, 0, kMaxLandmarks);
  GridKey key = key_of(grid);
  Cache& c = cache();
  {
    const std::lock_guard lock(c.mutex);
    if (auto table = c.find(key, count, max_bytes)) {
      c.keep(table);
      return table;
    }
  }
  auto built = std::make_shared<const Landmarks>(grid, count, max_bytes);  // outside the lock
  const std::lock_guard lock(c.mutex);
  if (auto table = c.find(key, count, max_bytes)) {  // built meanwhile by another thread
    c.keep(table);
    return table;
  }
  c.entries.push_back({std::move(key), count, max_bytes, built});
  c.keep(built);
  return built;
}

std::shared_ptr<const Landmarks> world_landmarks(const Grid& grid, std::optional<int> count) {
  if (!count) return shared_landmarks(grid, kDefaultLandmarks, kDefaultLandmarkBytes);
  if (*count <= 0) return nullptr;
  return shared_landmarks(grid, *count, kMaxLandmarkBytes);
}

}  // namespace courier
