#include "sim/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/input_error.hpp"

namespace courier {

namespace {

void check_size(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxGridSide || height > kMaxGridSide ||
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxGridCells) {
    throw InputError("", 0, 0,
                     "grid size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is out of range: need 1.." + std::to_string(kMaxGridSide) +
                         " a side and at most " + std::to_string(kMaxGridCells) + " cells");
  }
}

}  // namespace

Grid random_grid(int width, int height, double density, Rng& rng) {
  check_size(width, height);
  if (!(density >= 0.0 && density <= 1.0)) {  // also rejects NaN
    throw InputError("", 0, 0, "obstacle density " + std::to_string(density) + " is not in [0, 1]");
  }
  Grid grid(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (rng.uniform() < density) grid.set_blocked({x, y}, true);
    }
  }
  return grid;
}

Grid random_grid(int width, int height, double density, std::uint64_t seed) {
  Rng rng(seed);
  return random_grid(width, height, density, rng);
}

// Flood fill from each unlabelled free cell in row-major order; the explicit
// stack keeps big open maps off the call stack.
std::vector<int> component_labels(const Grid& grid) {
  // A flood fill over row-major indices (a 512 x 512 map is a quarter of a
  // million cells, labelled at every run): components are numbered in the
  // order of their first cell, whatever order each is filled in.
  const int width = grid.width(), height = grid.height();
  std::vector<int> labels(grid.size(), -1);
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (grid.blocked(grid.cell(i))) labels[i] = -2;
  std::vector<int> stack;
  int next_label = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != -1) continue;
    labels[i] = next_label;
    stack.push_back(static_cast<int>(i));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int x = c % width, y = c / width;
      auto visit = [&](int n) {
        if (labels[static_cast<std::size_t>(n)] == -1) {
          labels[static_cast<std::size_t>(n)] = next_label;
          stack.push_back(n);
        }
      };
      if (x > 0) visit(c - 1);
      if (x + 1 < width) visit(c + 1);
      if (y > 0) visit(c - width);
      if (y + 1 < height) visit(c + width);
    }
    ++next_label;
  }
  for (int& label : labels) label = std::max(label, -1);
  return labels;
}

std::vector<Cell> largest_component(const Grid& grid) {
  const std::vector<int> labels = component_labels(grid);
  const int components = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::size_t> sizes(static_cast<std::size_t>(components), 0);
  for (const int label : labels) {
    if (label >= 0) ++sizes[static_cast<std::size_t>(label)];
  }
  // max_element returns the first maximum: ties go to the lowest label.
  const auto largest = std::max_element(sizes.begin(), sizes.end());
  std::vector<Cell> cells;
  if (largest == sizes.end()) return cells;
  const int label = static_cast<int>(largest - sizes.begin());
  cells.reserve(*largest);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) cells.push_back(grid.cell(i));
  }
  return cells;
}

World place_locations(Grid grid, int deliveries, Rng& rng) {
  if (deliveries < 0) {
    throw InputError("", 0, 0,
                     "number of deliveries must be >= 0, got " + std::to_string(deliveries));
  }
  std::vector<Cell> candidates = largest_component(grid);
  const std::size_t available = candidates.size();
  const std::size_t needed = static_cast<std::size_t>(deliveries) + 1;
  if (available < needed) {
    throw InputError("", 0, 0,
                     "world has " + std::to_string(available) +
                         " free cells in its largest component, need " + std::to_string(needed) +
                         " (a start and " + std::to_string(deliveries) + " deliveries)",
                     InputError::Kind::world);
  }
  // Partial Fisher-Yates: the first `needed` entries become a uniform sample
  // without replacement, in a uniformly random order.
  for (std::size_t i = 0; i < needed; ++i) {
    const auto j = i + static_cast<std::size_t>(rng.below(candidates.size() - i));
    std::swap(candidates[i], candidates[j]);
  }
  World world{std::move(grid), candidates[0], {}};
  world.deliveries.assign(candidates.begin() + 1,
                          candidates.begin() + static_cast<std::ptrdiff_t>(needed));
  return world;
}

World random_world(int width, int height, double density, int deliveries, std::uint64_t seed) {
  Rng rng(seed);
  Grid grid = random_grid(width, height, density, rng);
  return place_locations(std::move(grid), deliveries, rng);
}

}  // namespace courier
