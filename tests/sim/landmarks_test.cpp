// The landmark table (sim/landmarks.hpp) against BFS (sim/bfs.hpp, which
// shares no code with it): its distances are exact, the landmarks follow the
// documented farthest-point rule, and the bound is admissible and consistent
// on every Moving AI map of tests/data; the same grid gives the same table,
// and the distance width and memory follow the rule the header states.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "sim/bfs.hpp"
#include "sim/grid.hpp"
#include "sim/landmarks.hpp"
#include "sim/world_generator.hpp"
#include "tools/scenario/map_files.hpp"

namespace {

using namespace courier;
namespace fs = std::filesystem;

bool sanitized() {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s != nullptr && std::string_view(s) == "1";
}

std::vector<std::string> movingai_maps() {
  std::vector<std::string> maps;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(COURIER_DATA_DIR) / "movingai"))
    if (entry.path().extension() == ".map") maps.push_back(entry.path().string());
  std::sort(maps.begin(), maps.end());
  return maps;
}

Grid ascii_grid(const std::vector<std::string>& rows) {
  Grid grid(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) grid.set_blocked({x, y}, rows[y][x] == '#');
  return grid;
}

Cell random_free_cell(const Grid& grid, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> x(0, grid.width() - 1), y(0, grid.height() - 1);
  for (;;) {
    const Cell c{x(rng), y(rng)};
    if (grid.free(c)) return c;
  }
}

// The landmarks are the documented farthest-point choice, recomputed from
// BFS: the first is the cell farthest from the seed (the first cell of the
// largest component), each next maximises the least distance to those
// before; ties toward the smallest row-major index. And each column is
// exactly that landmark's BFS distances (-1 off its component).
void check_selection(const Grid& grid, const Landmarks& table) {
  const std::vector<Cell> component = largest_component(grid);
  REQUIRE(!component.empty());
  REQUIRE(table.count() == std::min<int>(16, static_cast<int>(component.size())));
  std::vector<int> least(grid.size(), -1);
  const std::vector<int> from_seed = bfs_distances(grid, component.front());
  for (const Cell c : component) least[grid.index(c)] = from_seed[grid.index(c)];
  for (int i = 0; i < table.count(); ++i) {
    CAPTURE(i);
    // The expected choice: the largest `least`, first in row-major order.
    std::size_t expected = 0;
    for (std::size_t j = 0; j < least.size(); ++j)
      if (least[j] > least[expected]) expected = j;
    CHECK(grid.index(table.cells()[static_cast<std::size_t>(i)]) == expected);
    const std::vector<int> d = bfs_distances(grid, table.cells()[static_cast<std::size_t>(i)]);
    for (std::size_t j = 0; j < grid.size(); ++j) {
      REQUIRE(table.distance(i, grid.cell(j)) == d[j]);
      if (i == 0)
        least[j] = d[j];
      else if (d[j] >= 0)
        least[j] = std::min(least[j], d[j]);
    }
  }
}

}  // namespace

TEST_CASE("the landmarks are the farthest-point choice and their distances are BFS's") {
  // Two rooms joined by a door, and an island (a second, smaller component).
  const Grid rooms = ascii_grid({
      "......#.....",
      "......#.....",
      "............",
      "......#..#..",
      "######...#.#",
      "..#...#..#..",
  });
  check_selection(rooms, Landmarks(rooms, 16));
  // A component of fewer cells than asked: one landmark per cell.
  const Grid tiny = ascii_grid({"..#", "###", "#.."});
  const Landmarks few(tiny, 16);
  CHECK(few.count() == 2);
  check_selection(tiny, few);
  // Maps of each kind (a subset under the sanitizers).
  for (const char* name : {"dao/den312d.map", "room/8room_000.map", "mapf/random-32-32-20.map"}) {
    CAPTURE(name);
    if (sanitized() && std::string_view(name) != "mapf/random-32-32-20.map") continue;
    const Grid grid = load_map((fs::path(COURIER_DATA_DIR) / "movingai" / name).string());
    check_selection(grid, Landmarks(grid, 16));
  }
}

TEST_CASE("the bound is admissible and consistent against BFS on every Moving AI map") {
  const std::vector<std::string> maps = movingai_maps();
  REQUIRE(maps.size() >= 30);
  // 4 goals x 50 starts per map; under the sanitizers every fourth map.
  const int goals = 4, starts = 50;
  for (std::size_t m = 0; m < maps.size(); m += sanitized() ? 4 : 1) {
    CAPTURE(maps[m]);
    const Grid grid = load_map(maps[m]);
    const Landmarks table(grid, 16);
    REQUIRE(table.count() == 16);
    std::mt19937_64 rng(m + 1);
    long long tighter = 0;  // pairs where a landmark beats Manhattan
    for (int g = 0; g < goals; ++g) {
      const Cell goal = random_free_cell(grid, rng);
      const std::vector<int> truth = bfs_distances(grid, goal);
      CHECK(table.lower_bound(goal, goal) == 0);
      for (int s = 0; s < starts; ++s) {
        const Cell a = random_free_cell(grid, rng);
        const int h = table.lower_bound(a, goal);
        CAPTURE(a.x);
        CAPTURE(a.y);
        CHECK(h >= manhattan(a, goal));
        CHECK(h == table.lower_bound(goal, a));
        if (truth[grid.index(a)] >= 0) CHECK(h <= truth[grid.index(a)]);
        tighter += h > manhattan(a, goal);
        for (const Cell move : kMoves) {
          const Cell b = a + move;
          if (grid.free(b)) CHECK(std::abs(h - table.lower_bound(b, goal)) <= 1);
        }
      }
    }
    CHECK(tighter > 0);
  }
}

TEST_CASE("the same grid gives the same table, and one table is shared per grid") {
  const Grid grid = load_map((fs::path(COURIER_DATA_DIR) / "movingai/room/8room_000.map").string());
  const Grid copy = grid;
  const Landmarks a(grid, 12), b(copy, 12);
  REQUIRE(a.cells() == b.cells());
  for (std::size_t j = 0; j < grid.size(); j += 7)
    for (int i = 0; i < a.count(); ++i)
      REQUIRE(a.distance(i, grid.cell(j)) == b.distance(i, grid.cell(j)));

  const auto shared = shared_landmarks(grid, 12);
  CHECK(shared_landmarks(copy, 12) == shared);  // equal grids: the same table
  CHECK(shared->cells() == a.cells());
  CHECK(shared_landmarks(grid, 8) != shared);  // another count: another table
  Grid changed = grid;
  const Cell c = a.cells().back();
  changed.set_blocked(c, true);
  const auto other = shared_landmarks(changed, 12);
  CHECK(other != shared);
  CHECK(other->distance(0, c) == -1);
  // The default: 16 landmarks within 64 MiB; 0 given: no table.
  CHECK(world_landmarks(grid, std::nullopt)->count() == kDefaultLandmarks);
  CHECK(world_landmarks(grid, 5)->count() == 5);
  CHECK(world_landmarks(grid, 0) == nullptr);
}

TEST_CASE("distances are 2 bytes unless twice the seed's eccentricity needs 4") {
  // A serpentine corridor of 151 rows of 300 cells: one path of about
  // 45,000 cells, so distances (up to twice the seed's eccentricity) pass 65,534.
  Grid snake(300, 301);
  for (int y = 1; y < 301; y += 2)
    for (int x = 0; x < 300; ++x)
      if (x != ((y / 2) % 2 == 0 ? 299 : 0)) snake.set_blocked({x, y}, true);
  const Landmarks wide(snake, 3);
  CHECK(wide.bytes_per_distance() == 4);
  const std::vector<int> d = bfs_distances(snake, wide.cells()[0]);
  CHECK(*std::max_element(d.begin(), d.end()) > 45000);
  for (std::size_t j = 0; j < snake.size(); j += 5) CHECK(wide.distance(0, snake.cell(j)) == d[j]);
  CHECK(wide.lower_bound({0, 0}, {0, 300}) == bfs_distance(snake, {0, 0}, {0, 300}));
  CHECK(wide.memory_bytes() >= snake.size() * 3 * 4);

  const Grid grid = load_map((fs::path(COURIER_DATA_DIR) / "movingai/dao/den312d.map").string());
  const Landmarks narrow(grid, 16);
  CHECK(narrow.bytes_per_distance() == 2);
  CHECK(narrow.memory_bytes() >= grid.size() * 16 * 2);
  CHECK(narrow.memory_bytes() <= grid.size() * 16 * 2 + 16 * sizeof(Cell) + 64);
}

TEST_CASE("the budget sets k: the 4096 x 4096 limits world gets 2 landmarks in 64 MiB") {
  const Grid map = load_map((fs::path(COURIER_DATA_DIR) / "movingai/dao/den312d.map").string());
  const std::size_t per_landmark = map.size() * 2;
  CHECK(landmarks_for_budget(map, per_landmark - 1) == 0);
  CHECK(landmarks_for_budget(map, 3 * per_landmark) == 3);
  CHECK(landmarks_for_budget(map, std::size_t{1} << 40) == kMaxLandmarks);
  CHECK(Landmarks(map, 16, 5 * per_landmark + 1).count() == 5);
  CHECK(Landmarks(map, 0).count() == 0);
  CHECK(Landmarks(map, 0).lower_bound({1, 1}, {40, 60}) == manhattan({1, 1}, {40, 60}));

  // The world of scenarios/limits/4096-1000.yaml (seed 1, density 0.2); a
  // smaller one of the same kind under the sanitizers.
  const int side = sanitized() ? 1024 : 4096;
  const Grid grid = random_grid(side, side, kStandardDensity, 1);
  const int k = landmarks_for_budget(grid, kDefaultLandmarkBytes);
  CHECK(k == static_cast<int>(kDefaultLandmarkBytes / (grid.size() * 2)));
  if (sanitized()) return;
  CHECK(k == 2);
  const Landmarks table(grid, kDefaultLandmarks, kDefaultLandmarkBytes);
  CHECK(table.count() == 2);
  CHECK(table.bytes_per_distance() == 2);
  CHECK(table.memory_bytes() <= kDefaultLandmarkBytes + 64);
}
