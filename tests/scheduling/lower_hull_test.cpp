// The lower convex hull (scheduling/lower_hull.hpp) against a brute force
// on random point sets, collinear runs and repeated x included, and its
// falling part with each of the tolerances its callers use.
#include "scheduling/lower_hull.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "random_instances.hpp"

namespace courier::scheduling {
namespace {

// Brute force, O(n^3): p_i is a vertex iff it is the lowest point of its x
// (the first of equal ones) and lies strictly below the chord of every pair
// a, b with x_a < x_i < x_b. The chord test is cross-multiplied, so that on
// integer coordinates it is exact.
std::vector<Breakpoint> brute_lower_hull(const std::vector<Breakpoint>& p) {
  std::vector<Breakpoint> hull;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool vertex = true;
    for (std::size_t j = 0; j < p.size() && vertex; ++j)
      if (j != i && p[j].x == p[i].x && (p[j].y < p[i].y || (p[j].y == p[i].y && j < i)))
        vertex = false;
    for (std::size_t a = 0; a < p.size() && vertex; ++a)
      for (std::size_t b = 0; b < p.size() && vertex; ++b)
        if (p[a].x < p[i].x && p[i].x < p[b].x &&
            (p[i].y - p[a].y) * (p[b].x - p[a].x) >= (p[b].y - p[a].y) * (p[i].x - p[a].x))
          vertex = false;
    if (vertex) hull.push_back(p[i]);
  }
  return hull;
}

bool same(const std::vector<Breakpoint>& a, const std::vector<Breakpoint>& b) {
  return std::equal(
      a.begin(), a.end(), b.begin(), b.end(),
      [](const Breakpoint& p, const Breakpoint& q) { return p.x == q.x && p.y == q.y; });
}

// n points with x not decreasing: integers on a small grid (many collinear
// runs and repeated x, exact arithmetic), or reals in general position.
std::vector<Breakpoint> random_points(testing::Draw& draw, std::size_t n, bool grid) {
  std::vector<Breakpoint> p;
  for (std::size_t i = 0; i < n; ++i)
    p.push_back(grid ? Breakpoint{double(draw.integer(0, 8)), double(draw.integer(0, 8))}
                     : Breakpoint{draw.uniform(0, 10), draw.uniform(0, 10)});
  std::stable_sort(p.begin(), p.end(),
                   [](const Breakpoint& a, const Breakpoint& b) { return a.x < b.x; });
  return p;
}

}  // namespace

TEST_CASE("the lower hull is the brute force's on random sets, collinear and repeated x included") {
  testing::Draw draw(21);
  for (int trial = 0; trial < 4000; ++trial) {
    const bool grid = trial % 4 != 0;
    const auto n = static_cast<std::size_t>(draw.integer(1, 14));
    const std::vector<Breakpoint> p = random_points(draw, n, grid);
    const std::vector<Breakpoint> hull = lower_hull(p);
    INFO("trial " << trial << ", " << n << " points");
    CHECK(same(hull, brute_lower_hull(p)));
    // Convex, x strictly increasing: every turn strictly counter-clockwise.
    for (std::size_t i = 2; i < hull.size(); ++i) {
      const Breakpoint &a = hull[i - 2], &b = hull[i - 1], &c = hull[i];
      CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0);
    }
  }
}

TEST_CASE("the lower hull by hand: a collinear run, a point above, repeated x") {
  // (1, 1) is on the chord from (0, 2) to (2, 0); (3, 5) is above.
  CHECK(same(lower_hull(std::vector<Breakpoint>{{0, 2}, {1, 1}, {2, 0}, {3, 5}}),
             {{0, 2}, {2, 0}, {3, 5}}));
  // Of the points at x = 1 only the lowest; at the ends too.
  CHECK(same(lower_hull(std::vector<Breakpoint>{{0, 4}, {0, 3}, {1, 9}, {1, 1}, {2, 3}, {2, 2}}),
             {{0, 3}, {1, 1}, {2, 2}}));
  CHECK(same(lower_hull(std::vector<Breakpoint>{{0, 1}, {0, 1}}), {{0, 1}}));
  CHECK(lower_hull(std::vector<Breakpoint>{}).empty());
  // A dent: (2, 2.5) lies above the chord from (1, 2) to (3, 1).
  CHECK(same(lower_hull(std::vector<Breakpoint>{{0, 4}, {1, 2}, {2, 2.5}, {3, 1}}),
             {{0, 4}, {1, 2}, {3, 1}}));
}

TEST_CASE("the falling part stops where the hull stops falling, within the tolerance given") {
  // The hull (0, 3), (1, 1), (2, 0.5), (3, 0.5 - 1e-13), (4, 2): exactly,
  // its part down to the least y; 4 is rising.
  const std::vector<Breakpoint> p{{0, 3}, {1, 1}, {2, 0.5}, {3, 0.5 - 1e-13}, {4, 2}};
  CHECK(same(falling_hull(p, {}), {{0, 3}, {1, 1}, {2, 0.5}, {3, 0.5 - 1e-13}}));
  // 1e-13 lower is within either tolerance the tools use: not falling.
  CHECK(same(falling_hull(p, {.absolute = 1e-12}), {{0, 3}, {1, 1}, {2, 0.5}}));
  CHECK(same(falling_hull(p, {.relative = 1e-12}), {{0, 3}, {1, 1}, {2, 0.5}}));
  // Away from y = 1 the two differ: 1e-11 below 100 is more than 1e-12
  // absolute but only 1e-13 relative.
  const std::vector<Breakpoint> high{{0, 100}, {1, 100 - 1e-11}};
  CHECK(falling_hull(high, {.absolute = 1e-12}).size() == 2);
  CHECK(falling_hull(high, {.relative = 1e-12}).size() == 1);
  CHECK(falling_hull(std::vector<Breakpoint>{}, {}).empty());
  // A profile when PathProfile takes it; nothing for no points.
  const auto profile = falling_hull_profile(p, {});
  REQUIRE(profile);
  CHECK(profile->breakpoints().size() == 4);
  CHECK(!falling_hull_profile(std::vector<Breakpoint>{}, {}));
}

}  // namespace courier::scheduling
