// Random gridworlds (the paper's standard worlds) and placement of locations.
//
// Standard worlds (Boddy & Dean; docs/model.md): W x H cells, each blocked
// independently with probability p = kStandardDensity, from a seed. Cells are
// drawn in row-major order, one Rng::uniform() each, blocked iff u < p, so a
// seed names the same world on every platform.
//
// Placement draws the start and the deliveries uniformly without
// replacement from the free cells of the largest 4-connected component, so
// every location is reachable from every other. When that component is too
// small the generator says so (InputError) rather than retrying: a world
// that cannot hold the requested locations will not after a redraw either.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/grid.hpp"
#include "sim/rng.hpp"
#include "sim/world.hpp"

namespace courier {

inline constexpr double kStandardDensity = 0.2;

// Each cell blocked independently with probability `density` (uniform() <
// density). Throws InputError for a non-positive or absurd size (see
// kMaxGridSide, kMaxGridCells) or a density outside [0, 1].
Grid random_grid(int width, int height, double density, std::uint64_t seed);
// The same, drawing from `rng` (random_world uses this to continue one stream).
Grid random_grid(int width, int height, double density, Rng& rng);

// 4-connected components of the free cells: a label per cell index, -1 for
// blocked cells. Labels are 0, 1, ... in order of each component's first cell
// in row-major order.
std::vector<int> component_labels(const Grid& grid);

// The free cells of the largest 4-connected component (ties: lowest label),
// in row-major order; empty when every cell is blocked.
std::vector<Cell> largest_component(const Grid& grid);

// Start and `deliveries` further cells, all distinct and free, drawn with
// `rng` from the largest 4-connected component (ties: lowest label). Throws
// InputError (no file) when the component has fewer than deliveries + 1
// cells or deliveries < 0; never loops.
World place_locations(Grid grid, int deliveries, Rng& rng);

// random_grid then place_locations from one Rng(seed); its grid equals
// random_grid(width, height, density, seed).
World random_world(int width, int height, double density, int deliveries, std::uint64_t seed);

}  // namespace courier
