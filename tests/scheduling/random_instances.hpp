// Seeded, portable random instances for the scheduling tests: std::mt19937_64
// (a fully specified engine) with our own uniform draws, never the std
// distributions (they differ between standard libraries).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <vector>

#include "scheduling/path_profile.hpp"

namespace courier::scheduling::testing {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // 10^U(lo, hi): spans decades evenly.
  double decades(double lo, double hi) { return std::pow(10.0, uniform(lo, hi)); }
  // Uniform integer in [lo, hi] (tiny bias irrelevant here: floor of a 53-bit double).
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }

 private:
  std::mt19937_64 engine_;
};

// Integer or real leg lengths, 1..max_legs of them, now and then a zero leg.
inline std::vector<double> random_legs(Draw& draw, int max_legs) {
  std::vector<double> legs(static_cast<std::size_t>(draw.integer(1, max_legs)));
  const bool integral = draw.uniform() < 0.5;
  for (double& d : legs) {
    d = integral ? draw.integer(1, 80) : draw.uniform(0.5, 80.0);
    if (draw.uniform() < 0.03) d = 0;
  }
  return legs;
}

// The paper's profile with c = (b - a)/(tau_pt v) from about 0.01 to 300.
inline PathProfile random_paper_profile(Draw& draw) {
  const double a = draw.uniform(1.0, 1.2);
  const double b = a + draw.uniform(0.2, 3.0);
  return PathProfile::paper(a, b, draw.decades(-2, 1), draw.decades(-1, 1));
}

// A random convex falling profile with 1..7 segments, slopes over decades.
inline PathProfile random_convex_profile_once(Draw& draw) {
  const int m = draw.integer(1, 7);
  std::vector<double> slopes(static_cast<std::size_t>(m));
  double s = draw.decades(-1.5, 2);
  for (double& v : slopes) {
    v = s;
    s *= draw.uniform() < 0.15 ? 1.0 : draw.uniform(0.05, 0.95);  // equal slopes now and then
  }
  std::vector<Breakpoint> points{{0.0, 0.0}};
  double x = 0;
  std::vector<double> widths;
  for (int j = 0; j < m; ++j) widths.push_back(draw.decades(-2, 0.7));
  double drop = 0;
  for (int j = 0; j < m; ++j)
    drop += slopes[static_cast<std::size_t>(j)] * widths[static_cast<std::size_t>(j)];
  const double y_end = draw.uniform(0.2, 2.0);
  double y = y_end + drop;
  points[0].y = y;
  for (int j = 0; j < m; ++j) {
    x += widths[static_cast<std::size_t>(j)];
    y -= slopes[static_cast<std::size_t>(j)] * widths[static_cast<std::size_t>(j)];
    points.push_back({x, std::max(y, y_end)});
  }
  points.back().y = y_end;
  return PathProfile::piecewise(points);
}

// Redraws the rare list whose rounded equal slopes come out a hair non-convex.
inline PathProfile random_convex_profile(Draw& draw) {
  for (;;) {
    try {
      return random_convex_profile_once(draw);
    } catch (const std::invalid_argument&) {
    }
  }
}

inline bool sanitized() {
  const char* v = std::getenv("COURIER_SANITIZED");
  return v != nullptr && v[0] == '1';
}

}  // namespace courier::scheduling::testing
