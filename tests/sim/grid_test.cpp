// The gridworld: seeded randomness, random grids, components, placement of
// locations, BFS distances and ASCII rendering.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "sim/ascii_render.hpp"
#include "sim/bfs.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"

using namespace courier;

namespace {

// Instance counts are cut by 4 under the sanitizers (tools/test sets this).
int scaled(int count) {
  const char* sanitized = std::getenv("COURIER_SANITIZED");
  return sanitized && std::string(sanitized) == "1" ? std::max(1, count / 4) : count;
}

Grid grid_from(const std::vector<std::string>& rows) {
  Grid grid(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      grid.set_blocked({x, y},
                       rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '#');
    }
  }
  return grid;
}

// Distances by relaxing every free cell against its neighbours until nothing
// changes (Bellman-Ford on unit edges): slow, but shares nothing with BFS.
std::vector<int> relaxed_distances(const Grid& grid, Cell source) {
  constexpr int kInf = 1 << 29;
  std::vector<int> dist(grid.size(), kInf);
  if (grid.free(source)) dist[grid.index(source)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const Cell c{x, y};
        if (grid.blocked(c)) continue;
        for (const Cell m : kMoves) {
          const Cell n = c + m;
          if (grid.free(n) && dist[grid.index(n)] + 1 < dist[grid.index(c)]) {
            dist[grid.index(c)] = dist[grid.index(n)] + 1;
            changed = true;
          }
        }
      }
    }
  }
  for (int& d : dist) d = d == kInf ? -1 : d;
  return dist;
}

std::size_t largest_component_size(const std::vector<int>& labels) {
  std::vector<std::size_t> sizes;
  for (const int l : labels) {
    if (l < 0) continue;
    if (static_cast<std::size_t>(l) >= sizes.size()) sizes.resize(static_cast<std::size_t>(l) + 1);
    ++sizes[static_cast<std::size_t>(l)];
  }
  return sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
}

}  // namespace

TEST_CASE("Rng reproduces the reference xoshiro256** stream seeded by splitmix64") {
  // Expected values from an independent transcription of the reference C
  // code (Blackman & Vigna), seeding the four state words with splitmix64.
  Rng zero(0);
  CHECK(zero.next() == 0x99ec5f36cb75f2b4ULL);
  CHECK(zero.next() == 0xbf6e1f784956452aULL);
  CHECK(zero.next() == 0x1a5f849d4933e6e0ULL);
  CHECK(zero.next() == 0x6aa594f1262d2d2cULL);
  Rng answer(42);
  CHECK(answer.next() == 0x15780b2e0c2ec716ULL);
  CHECK(answer.next() == 0x6104d9866d113a7eULL);
}

TEST_CASE("Rng::below matches Lemire's method written with 128-bit arithmetic") {
  __extension__ using u128 = unsigned __int128;
  // Lemire (2019), Algorithm 5, on the same raw stream.
  const auto reference = [](Rng& raw, std::uint64_t n) {
    u128 m = static_cast<u128>(raw.next()) * n;
    if (static_cast<std::uint64_t>(m) < n) {
      const std::uint64_t t = (0 - n) % n;
      while (static_cast<std::uint64_t>(m) < t) m = static_cast<u128>(raw.next()) * n;
    }
    return static_cast<std::uint64_t>(m >> 64);
  };
  // Large n make rejection frequent (about half the draws for 2^63 + 1).
  for (const std::uint64_t n :
       {1ULL, 2ULL, 7ULL, 1000ULL, 1ULL << 40, (1ULL << 63) + 1, ~0ULL - 3, ~0ULL}) {
    Rng a(n), b(n);
    bool same = true;
    for (int i = 0; i < 2000; ++i) same = same && a.below(n) == reference(b, n);
    CHECK_MESSAGE(same, "n = " << n);
  }
}

TEST_CASE("Rng draws stay in range and are close to uniform") {
  Rng rng(7);
  std::vector<int> counts(6, 0);
  const int draws = 60000;
  for (int i = 0; i < draws; ++i) {
    const int v = rng.between(-2, 3);
    REQUIRE(v >= -2);
    REQUIRE(v <= 3);
    ++counts[static_cast<std::size_t>(v + 2)];
  }
  double chi2 = 0;
  for (const int c : counts) chi2 += (c - draws / 6.0) * (c - draws / 6.0) / (draws / 6.0);
  CHECK(chi2 < 25.0);  // 5 degrees of freedom: P(chi2 > 25) < 2e-4
  double sum = 0;
  for (int i = 0; i < draws; ++i) {
    const double u = rng.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  CHECK(sum / draws == doctest::Approx(0.5).epsilon(0.01));
  CHECK(rng.between(5, 5) == 5);
  CHECK(Rng(1).between(INT32_MIN, INT32_MAX) == Rng(1).between(INT32_MIN, INT32_MAX));
}

TEST_CASE("Rng::shuffle permutes, and every arrangement of three items occurs about equally") {
  Rng rng(11);
  std::vector<int> counts(6, 0);
  const int trials = 30000;
  for (int t = 0; t < trials; ++t) {
    std::vector<int> v{0, 1, 2};
    rng.shuffle(v);
    REQUIRE(std::is_permutation(v.begin(), v.end(), std::vector<int>{0, 1, 2}.begin()));
    // Lexicographic rank of the permutation.
    const int rank = v[0] * 2 + (v[1] > v[2] ? 1 : 0);
    ++counts[static_cast<std::size_t>(rank)];
  }
  for (const int c : counts) CHECK(std::abs(c - trials / 6) < 400);  // ~ 6.2 sd
}

TEST_CASE("random_grid blocks a fraction close to the density, for several densities") {
  for (const double p : {0.0, 0.1, 0.2, 0.4, 1.0}) {
    const Grid g = random_grid(512, 512, p, 3);
    const double blocked =
        1.0 - static_cast<double>(g.free_count()) / static_cast<double>(g.size());
    // sd of the fraction is sqrt(p(1-p)/262144) <= 0.001; allow 5 sd.
    CHECK(std::abs(blocked - p) < 0.005);
  }
}

TEST_CASE("random_grid is deterministic per seed and differs between seeds") {
  CHECK(random_grid(64, 64, 0.2, 1) == random_grid(64, 64, 0.2, 1));
  CHECK(random_grid(64, 64, 0.2, 1) != random_grid(64, 64, 0.2, 2));
  CHECK(random_grid(64, 64, 0.2, 1) != random_grid(64, 64, 0.3, 1));
  const Grid g = random_grid(40, 30, 0.2, 9);
  CHECK(g.width() == 40);
  CHECK(g.height() == 30);
}

TEST_CASE("random_grid draws row-major, one uniform() per cell, blocked iff below the density") {
  Rng rng(5);
  const Grid g = random_grid(7, 5, 0.35, 5);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) CHECK(g.blocked({x, y}) == (rng.uniform() < 0.35));
  }
}

TEST_CASE("random_grid rejects bad sizes and densities with InputError") {
  CHECK_THROWS_AS(random_grid(0, 5, 0.2, 1), InputError);
  CHECK_THROWS_AS(random_grid(5, -1, 0.2, 1), InputError);
  CHECK_THROWS_AS(random_grid(kMaxGridSide + 1, 1, 0.2, 1), InputError);
  CHECK_THROWS_AS(random_grid(60000, 60000, 0.2, 1), InputError);  // too many cells
  CHECK_THROWS_AS(random_grid(5, 5, -0.1, 1), InputError);
  CHECK_THROWS_AS(random_grid(5, 5, 1.5, 1), InputError);
  CHECK_THROWS_AS(random_grid(5, 5, std::nan(""), 1), InputError);
}

TEST_CASE("component labels agree with BFS reachability and are numbered in row-major order") {
  for (int t = 0; t < scaled(150); ++t) {
    const double p = 0.2 + 0.1 * (t % 4);
    const Grid g = random_grid(11, 8, p, static_cast<std::uint64_t>(100 + t));
    const std::vector<int> labels = component_labels(g);
    REQUIRE(labels.size() == g.size());
    int next_new = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const Cell s = g.cell(i);
      if (g.blocked(s)) {
        CHECK(labels[i] == -1);
        continue;
      }
      CHECK(labels[i] <= next_new);  // first cells of components appear in order
      if (labels[i] == next_new) ++next_new;
      const std::vector<int> dist = bfs_distances(g, s);
      for (std::size_t j = 0; j < g.size(); ++j) {
        if (g.free(g.cell(j))) CHECK((dist[j] >= 0) == (labels[j] == labels[i]));
      }
    }
  }
}

TEST_CASE("component labels of a hand-drawn grid") {
  const Grid g = grid_from({"..#.", "###.", ".#.."});
  CHECK(component_labels(g) == std::vector<int>{0, 0, -1, 1, -1, -1, -1, 1, 2, -1, 1, 1});
}

TEST_CASE("largest_component gives the biggest component's cells in row-major order") {
  const Grid g = grid_from({"..#..", "#####", "....."});
  const std::vector<Cell> cells = largest_component(g);
  REQUIRE(cells.size() == 5);
  for (int x = 0; x < 5; ++x) CHECK(cells[static_cast<std::size_t>(x)] == Cell{x, 2});
  // Ties go to the lowest label, as in place_locations.
  CHECK(largest_component(grid_from({"..#..", "#####"})) == std::vector<Cell>{{0, 0}, {1, 0}});
  CHECK(largest_component(grid_from({"###", "###"})).empty());
  for (int t = 0; t < scaled(50); ++t) {
    const Grid r = random_grid(20, 14, 0.35, static_cast<std::uint64_t>(t));
    CHECK(largest_component(r).size() == largest_component_size(component_labels(r)));
  }
}

TEST_CASE("on standard 64x64 worlds at p = 0.2 the largest component holds nearly all free cells") {
  // Measured mean over 2,000 seeds: 0.9967 (min 0.983); p = 0.2 is far from
  // the site-percolation threshold (free fraction 0.593).
  double sum = 0;
  const int worlds = scaled(200);
  for (int s = 0; s < worlds; ++s) {
    const Grid g = random_grid(64, 64, kStandardDensity, static_cast<std::uint64_t>(s));
    sum += static_cast<double>(largest_component_size(component_labels(g))) /
           static_cast<double>(g.free_count());
  }
  CHECK(sum / worlds > 0.99);
}

TEST_CASE("place_locations draws distinct free mutually reachable cells of the largest component") {
  for (int t = 0; t < scaled(300); ++t) {
    const Grid g = random_grid(16, 12, 0.3, static_cast<std::uint64_t>(t));
    Rng rng(static_cast<std::uint64_t>(t) + 1000);
    const int k = 1 + t % 12;
    const World w = place_locations(g, k, rng);
    CHECK(w.grid == g);
    REQUIRE(w.deliveries.size() == static_cast<std::size_t>(k));
    std::set<Cell> seen{w.start};
    const std::vector<int> from_start = bfs_distances(w.grid, w.start);
    std::size_t reachable = 0;
    for (const int d : from_start) reachable += d >= 0 ? 1 : 0;
    CHECK(reachable == largest_component_size(component_labels(g)));
    for (const Cell d : w.deliveries) {
      CHECK(w.grid.free(d));
      CHECK(seen.insert(d).second);
      CHECK(from_start[w.grid.index(d)] >= 0);
    }
  }
}

TEST_CASE("place_locations picks the lowest-labelled component among equal largest ones") {
  const Grid g = grid_from({"..#..", "#####", "....."});
  // Components: {0,1} and {3,4} (size 2), bottom row (size 5).
  Rng rng(1);
  const World w = place_locations(g, 4, rng);
  CHECK(w.start.y == 2);
  for (const Cell d : w.deliveries) CHECK(d.y == 2);
  const Grid tie = grid_from({"..#..", "#####"});
  for (int s = 0; s < 20; ++s) {
    Rng r(static_cast<std::uint64_t>(s));
    const World tw = place_locations(tie, 1, r);
    CHECK(tw.start.x < 2);
    CHECK(tw.deliveries[0].x < 2);
  }
}

TEST_CASE("place_locations samples start cells uniformly") {
  const Grid g(2, 2);
  std::vector<int> counts(4, 0);
  Rng rng(3);
  for (int i = 0; i < 8000; ++i) ++counts[g.index(place_locations(g, 0, rng).start)];
  for (const int c : counts) CHECK(std::abs(c - 2000) < 250);  // ~ 6.5 sd
}

TEST_CASE("place_locations reports impossible worlds instead of looping") {
  Grid blocked(3, 3);
  for (std::size_t i = 0; i < blocked.size(); ++i) blocked.set_blocked(blocked.cell(i), true);
  Rng rng(1);
  CHECK_THROWS_WITH_AS(place_locations(blocked, 1, rng),
                       doctest::Contains("world has 0 free cells in its largest component, need 2"),
                       InputError);
  const Grid open(3, 3);
  CHECK(place_locations(open, 8, rng).deliveries.size() == 8);  // uses every cell
  CHECK_THROWS_WITH_AS(place_locations(open, 9, rng), doctest::Contains("has 9 free cells"),
                       InputError);
  CHECK_THROWS_AS(place_locations(open, -1, rng), InputError);
  // Two components of 4: 5 locations do not fit in one although 8 cells are free.
  const Grid split = grid_from({"..#..", "..#.."});
  CHECK_THROWS_WITH_AS(place_locations(split, 4, rng), doctest::Contains("has 4 free cells"),
                       InputError);
  CHECK_THROWS_AS(random_world(4, 4, 1.0, 3, 1), InputError);
}

TEST_CASE("random_world is deterministic per seed and its grid is random_grid of the same seed") {
  const World a = random_world(64, 64, kStandardDensity, 12, 77);
  const World b = random_world(64, 64, kStandardDensity, 12, 77);
  CHECK(a.grid == b.grid);
  CHECK(a.start == b.start);
  CHECK(a.deliveries == b.deliveries);
  CHECK(a.grid == random_grid(64, 64, kStandardDensity, 77));
  const World c = random_world(64, 64, kStandardDensity, 12, 78);
  CHECK((c.grid != a.grid || c.deliveries != a.deliveries));
}

TEST_CASE("bfs distances equal an independent relaxation on tiny grids") {
  for (int t = 0; t < scaled(300); ++t) {
    const Grid g =
        random_grid(1 + t % 7, 1 + (t / 7) % 6, 0.1 * (t % 6), static_cast<std::uint64_t>(t));
    const Cell s = g.cell(static_cast<std::size_t>(t) % g.size());
    const std::vector<int> want = relaxed_distances(g, s);
    CHECK(bfs_distances(g, s) == want);
    for (std::size_t j = 0; j < g.size(); ++j) {
      CHECK(bfs_distance(g, s, g.cell(j)) == want[j]);
    }
  }
}

TEST_CASE("bfs_path is a shortest chain of adjacent free cells between its ends") {
  for (int t = 0; t < scaled(300); ++t) {
    const Grid g = random_grid(9, 7, 0.3, static_cast<std::uint64_t>(t + 5000));
    const Cell from = g.cell(static_cast<std::size_t>(t * 7) % g.size());
    const Cell to = g.cell(static_cast<std::size_t>(t * 13 + 3) % g.size());
    const int d = relaxed_distances(g, from)[g.index(to)];
    const std::vector<Cell> path = bfs_path(g, from, to);
    if (d < 0) {
      CHECK(path.empty());
      continue;
    }
    REQUIRE(path.size() == static_cast<std::size_t>(d) + 1);
    CHECK(path.front() == from);
    CHECK(path.back() == to);
    for (std::size_t i = 0; i < path.size(); ++i) {
      CHECK(g.free(path[i]));
      if (i > 0) CHECK(manhattan(path[i - 1], path[i]) == 1);
    }
  }
}

TEST_CASE("bfs handles equal, blocked and out-of-grid endpoints") {
  const Grid g = grid_from({".#", ".."});
  CHECK(bfs_path(g, {0, 0}, {0, 0}) == std::vector<Cell>{{0, 0}});
  CHECK(bfs_distance(g, {0, 0}, {0, 0}) == 0);
  CHECK(bfs_distance(g, {0, 0}, {1, 0}) == -1);
  CHECK(bfs_path(g, {1, 0}, {0, 0}).empty());
  CHECK(bfs_distance(g, {0, 0}, {5, 5}) == -1);
  CHECK(bfs_distances(g, {1, 0}) == std::vector<int>(4, -1));
  CHECK(bfs_distances(g, {0, 0}) == std::vector<int>{0, -1, 1, 2});
}

TEST_CASE("render draws a 3x3 world with robot, path, goal and a delivery") {
  const Grid g = grid_from({"...", ".#.", "..."});
  Overlay overlay;
  overlay.robot = Cell{0, 0};
  overlay.path = {{0, 0}, {1, 0}, {2, 0}};
  overlay.goal = Cell{2, 0};
  overlay.deliveries = {{2, 2}};
  CHECK(render(g, overlay) ==
        "R*G\n"
        ".#.\n"
        "..1\n");
  CHECK(render(g) == "...\n.#.\n...\n");
}

TEST_CASE("render numbers deliveries 1-9, then a-z, then D") {
  CHECK(delivery_symbol(0) == '1');
  CHECK(delivery_symbol(8) == '9');
  CHECK(delivery_symbol(9) == 'a');
  CHECK(delivery_symbol(34) == 'z');
  CHECK(delivery_symbol(35) == 'D');
  const Grid g(12, 1);
  Overlay overlay;
  for (int x = 0; x < 12; ++x) overlay.deliveries.push_back({x, 0});
  overlay.deliveries.push_back({40, 0});  // outside: ignored
  CHECK(render(g, overlay) == "123456789abc\n");
}

TEST_CASE("render of a window pads cells outside the grid with spaces") {
  const Grid g = grid_from({"..#", "#.."});
  Overlay overlay;
  overlay.robot = Cell{2, 1};
  CHECK(render(g, overlay, {1, 0}, 3, 3) == ".# \n.R \n   \n");
  CHECK(render(g, overlay, {-1, -1}, 2, 2) == "  \n .\n");
  CHECK(render(g, overlay, {0, 0}, 0, 4).empty());
}
