// Tours: TSPLIB reading and distances against the published optima, Held-Karp
// against brute force, 2-opt and Or-opt against Held-Karp and TSPLIB, and the
// anytime contract (resume == uninterrupted, start fixed).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planners/held_karp.hpp"
#include "planners/or_opt.hpp"
#include "planners/two_opt.hpp"
#include "sim/input_error.hpp"
#include "tools/scenario/tsplib.hpp"

using namespace courier;

namespace {

const std::string kTsplib = std::string(COURIER_DATA_DIR) + "/tsplib/";

// Counts shrink up to 10x under the sanitizers (tools/test sets this).
int scaled(int count) {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s && std::string(s) == "1" ? std::max(1, count / 10) : count;
}

struct Published {
  std::string name;
  int n;
  std::int64_t optimal;
};

std::vector<Published> published() {
  std::ifstream in(kTsplib + "optima.tsv");
  REQUIRE(in);
  std::string header;
  std::getline(in, header);
  std::vector<Published> out;
  Published p;
  std::string type;
  while (in >> p.name >> p.n >> type >> p.optimal) out.push_back(p);
  REQUIRE(out.size() == 36);
  return out;
}

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

DistanceMatrix random_points(int n, std::mt19937_64& rng) {
  std::vector<Point> p;
  for (int k = 0; k < n; ++k) p.push_back({uniform(rng) * 100, uniform(rng) * 100});
  const EuclideanPoints e(p);
  return DistanceMatrix::from(n, e);
}

// Symmetric but not metric: integer weights 1..50.
DistanceMatrix random_weights(int n, std::mt19937_64& rng) {
  DistanceMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto w = static_cast<double>(1 + detail::bounded(rng, 50));
      m.set(i, j, w);
      m.set(j, i, w);
    }
  return m;
}

// Distinct cells of a 64x64 grid, Manhattan distance: the paper's gridworld.
DistanceMatrix grid_cities(int n, std::mt19937_64& rng) {
  std::vector<std::pair<int, int>> cells;
  while (static_cast<int>(cells.size()) < n) {
    const std::pair<int, int> c{static_cast<int>(detail::bounded(rng, 64)),
                                static_cast<int>(detail::bounded(rng, 64))};
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  }
  return DistanceMatrix::from(n, [&](int i, int j) {
    return std::abs(cells[i].first - cells[j].first) + std::abs(cells[i].second - cells[j].second);
  });
}

// The reference optimum by trying every order of the cities after 0.
double brute_force(const DistanceMatrix& d, TourKind kind) {
  Tour t(static_cast<std::size_t>(d.size()));
  for (int k = 0; k < d.size(); ++k) t[k] = k;
  double best = tour_length(d, t, kind);
  while (std::next_permutation(t.begin() + 1, t.end()))
    best = std::min(best, tour_length(d, t, kind));
  return best;
}

// Independent check of 2-opt local optimality: builds every reversal of
// t[i..j] (i >= 1, so tour[0] stays) and measures it from scratch.
bool no_improving_reversal(const DistanceMatrix& d, const Tour& t, TourKind kind) {
  const double len = tour_length(d, t, kind);
  for (std::size_t i = 1; i < t.size(); ++i)
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      Tour u = t;
      std::reverse(u.begin() + static_cast<std::ptrdiff_t>(i),
                   u.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      if (tour_length(d, u, kind) < len - 1e-9) return false;
    }
  return true;
}

template <class Search>
Search run_to_end(Search s) {
  while (s.step(1000) != Outcome::complete) {
  }
  return s;
}

}  // namespace

TEST_CASE("every TSPLIB instance reads with the published dimension") {
  for (const Published& p : published()) {
    CAPTURE(p.name);
    const TsplibInstance inst = read_tsplib(kTsplib + p.name + ".tsp");
    CHECK(inst.size() == p.n);
  }
}

TEST_CASE("every published optimal tour measures exactly the published optimum") {
  int tours = 0;
  for (const Published& p : published()) {
    const std::string path = kTsplib + p.name + ".opt.tour";
    if (!std::filesystem::exists(path)) continue;
    CAPTURE(p.name);
    const TsplibInstance inst = read_tsplib(kTsplib + p.name + ".tsp");
    const Tour t = read_tsplib_tour(path, inst.size());
    REQUIRE(is_tour(t, inst.size()));
    std::int64_t len = 0;
    for (std::size_t k = 0; k < t.size(); ++k) len += inst.distance(t[k], t[(k + 1) % t.size()]);
    CHECK(len == p.optimal);
    ++tours;
  }
  CHECK(tours == 27);
}

TEST_CASE("TSPLIB distance functions give the documented integers") {
  const auto one = [](const std::string& type, double x1, double y1, double x2, double y2) {
    std::istringstream in("NAME: t\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: " + type +
                          "\nNODE_COORD_SECTION\n1 " + std::to_string(x1) + " " +
                          std::to_string(y1) + "\n2 " + std::to_string(x2) + " " +
                          std::to_string(y2) + "\nEOF\n");
    return parse_tsplib(in, "inline").distance(0, 1);
  };
  CHECK(one("EUC_2D", 0, 0, 3, 4) == 5);
  CHECK(one("EUC_2D", 0, 0, 1, 1) == 1);    // nint(1.414)
  CHECK(one("EUC_2D", 0, 0, 1.5, 0) == 2);  // nint rounds half up
  CHECK(one("CEIL_2D", 0, 0, 1, 1) == 2);
  CHECK(one("ATT", 0, 0, 10, 0) == 4);   // r = 3.16, nint 3 < r
  CHECK(one("ATT", 0, 0, 30, 0) == 10);  // r = 9.49, nint 9 < r
  CHECK(one("MAN_2D", 0, 0, 3, 4) == 7);
  CHECK(one("MAX_2D", 0, 0, 3, 4) == 4);
  // GEO: one degree of latitude (DDD.MM 1.00 vs 0.00) along a meridian is
  // RRR * pi/180 = 111.3 km; truncation +1.0 gives 112.
  CHECK(one("GEO", 0, 0, 1, 0) == 112);
  // 0.30 is 30 minutes = half a degree, not 0.3 degrees: 55.66 -> 56.
  CHECK(one("GEO", 0, 0, 0.3, 0) == 56);
}

TEST_CASE("all explicit matrix formats read the same symmetric matrix") {
  // 1-2: 1, 1-3: 2, 1-4: 3, 2-3: 4, 2-4: 5, 3-4: 6
  const std::vector<std::pair<std::string, std::string>> formats = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 4 5\n2 4 0 6\n3 5 6 0"},
      {"UPPER_ROW", "1 2 3\n4 5\n6"},
      {"LOWER_ROW", "1\n2 4\n3 5 6"},
      {"UPPER_DIAG_ROW", "0 1 2 3 0 4 5 0 6 0"},
      {"LOWER_DIAG_ROW", "0 1 0 2 4\n0 3 5 6 0"},
  };
  for (const auto& [format, weights] : formats) {
    CAPTURE(format);
    std::istringstream in(
        "NAME : m\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
        "EDGE_WEIGHT_FORMAT : " +
        format + "\nEDGE_WEIGHT_SECTION\n" + weights + "\nEOF\n");
    const TsplibInstance inst = parse_tsplib(in, "inline");
    int want = 1;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j, ++want) {
        CHECK(inst.distance(i, j) == want);
        CHECK(inst.distance(j, i) == want);
      }
    CHECK(inst.distance(2, 2) == 0);
  }
}

TEST_CASE("malformed TSPLIB files throw InputError naming the line and what was expected") {
  struct Bad {
    std::string text;
    int line;
    const char* says;
  };
  const std::string head =
      "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n";
  const std::vector<Bad> cases = {
      {"NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_3D\n", 3, "EDGE_WEIGHT_TYPE"},
      {"NAME: x\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n", 3,
       "expected DIMENSION before NODE_COORD_SECTION"},
      {"NAME: x\nEDGE_WEIGHT_TYPE: EUC_2D\n", 2, "expected a DIMENSION"},
      {"DIMENSION: three\n", 1, "DIMENSION"},
      {"TYPE: ATSP\n", 1, "TYPE TSP"},
      {head + "1 0 0\n2 1\nEOF\n", 8, "short NODE_COORD_SECTION: expected 9 numbers, got 5"},
      {head + "1 0 0\n2 0 zero\n", 7, "expected a coordinate (a number), got 'zero'"},
      {head + "1 0 0\n4 1 1\n", 7, "city id in 1..3"},
      {head + "1 0 0\n1 1 1\n", 7, "repeats"},
      {head + "1 0 0\n2 1 1\n3 2 2\nCAPACITY: 5\n", 9, "keyword"},
      {head + "1 0 0\n2 1 1\n3 2 2 9\n", 8, "end of NODE_COORD_SECTION"},
  };
  for (const Bad& bad : cases) {
    CAPTURE(bad.text);
    std::istringstream in(bad.text);
    try {
      parse_tsplib(in, "bad.tsp");
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.file() == "bad.tsp");
      CHECK(e.line() == bad.line);
      CHECK(std::string(e.what()).find(bad.says) != std::string::npos);
      MESSAGE(std::string(e.what()));
    }
  }
  // Explicit matrices and tours.
  const auto error_of = [](const std::string& text, bool tour) -> std::string {
    std::istringstream in(text);
    try {
      if (tour)
        parse_tsplib_tour(in, "bad", 3);
      else
        parse_tsplib(in, "bad");
    } catch (const InputError& e) {
      return std::to_string(e.line()) + ": " + e.what();
    }
    return "no error";
  };
  const std::string ex = "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\n";
  CHECK(
      error_of(ex + "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\nEOF\n", false)
          .find("7: bad:7:1: short EDGE_WEIGHT_SECTION: expected 3 numbers, got 2 before 'EOF'") ==
      0);
  CHECK(error_of(ex + "EDGE_WEIGHT_SECTION\n1 2 3\n", false).find("4: ") == 0);
  CHECK(error_of(ex + "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1 2\n9 0 3\n2 3 0\n",
                 false)
            .find("symmetric") != std::string::npos);
  CHECK(error_of(ex + "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2.5 3\n", false)
            .find("6: bad:6:3: expected an edge weight (an integer), got '2.5'") == 0);
  CHECK(error_of(ex, false).find("expected an EDGE_WEIGHT_SECTION") != std::string::npos);
  const std::string th = "TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n";
  CHECK(error_of(th + "1 2 3\n-1\nEOF\n", true) == "no error");
  CHECK(error_of(th + "1 2 4\n-1\n", true).find("4: bad:4:5: expected a city id in 1..3") == 0);
  CHECK(error_of(th + "1 2\n-1\n", true).find("5: ") == 0);
  CHECK(error_of(th + "1 2 3\nEOF\n", true).find("short TOUR_SECTION") != std::string::npos);
  CHECK(error_of("TYPE: TOUR\nDIMENSION: 4\n", true).find("2: ") == 0);  // not the instance's
  CHECK_THROWS_AS(read_tsplib(kTsplib + "no-such-file.tsp"), InputError);
}

TEST_CASE("Held-Karp equals brute force on random instances of up to 8 cities, open and closed") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < scaled(400); ++trial) {
    const int n = 1 + static_cast<int>(detail::bounded(rng, 8));
    const DistanceMatrix d = trial % 2 ? random_points(n, rng) : random_weights(n, rng);
    for (const TourKind kind : {TourKind::open, TourKind::closed}) {
      CAPTURE(n);
      const ExactTour hk = held_karp(d, kind);
      REQUIRE(is_tour(hk.tour, n));
      CHECK(hk.tour[0] == 0);
      CHECK(hk.length == doctest::Approx(tour_length(d, hk.tour, kind)));
      CHECK(hk.length == doctest::Approx(brute_force(d, kind)));
    }
  }
}

TEST_CASE("Held-Karp reproduces the published optimum of every instance up to 17 cities") {
  int checked = 0;
  for (const Published& p : published()) {
    if (p.n > 17) continue;
    CAPTURE(p.name);
    const DistanceMatrix d = read_tsplib(kTsplib + p.name + ".tsp").matrix();
    const ExactTour hk = held_karp(d, TourKind::closed);
    CHECK(hk.length == static_cast<double>(p.optimal));
    CHECK(tour_length(d, hk.tour, TourKind::closed) == static_cast<double>(p.optimal));
    ++checked;
  }
  CHECK(checked == 3);  // burma14, ulysses16, gr17
}

TEST_CASE("local search applied to a published optimal tour finds no improving move") {
  for (const Published& p : published()) {
    const std::string path = kTsplib + p.name + ".opt.tour";
    if (p.n > 1002 || !std::filesystem::exists(path)) continue;
    CAPTURE(p.name);
    const DistanceMatrix d = read_tsplib(kTsplib + p.name + ".tsp").matrix();
    const Tour opt = read_tsplib_tour(path, p.n);
    TwoOpt<DistanceMatrix> two(d, opt, TourKind::closed);
    CHECK(two.step(1) == Outcome::complete);
    CHECK(two.work_done() == 0);
    CHECK(two.best() == opt);
    OrOpt<DistanceMatrix> oropt(d, opt, TourKind::closed);
    CHECK(oropt.step(1) == Outcome::complete);
    CHECK(oropt.work_done() == 0);
    CHECK(oropt.best() == opt);
  }
}

TEST_CASE(
    "local optima on TSPLIB up to 200 cities are never below the optimum and a few percent above") {
  const int starts = scaled(10) >= 5 ? 6 : 2;
  double sum_two = 0, sum_or = 0;
  int count = 0;
  for (const Published& p : published()) {
    if (p.n > 200) continue;
    CAPTURE(p.name);
    const DistanceMatrix d = read_tsplib(kTsplib + p.name + ".tsp").matrix();
    std::mt19937_64 rng(11);
    double two_mean = 0, or_mean = 0;
    for (int s = 0; s < starts; ++s) {
      const Tour start = random_tour(p.n, rng);
      const auto two = run_to_end(TwoOpt<DistanceMatrix>(d, start, TourKind::closed));
      const auto oropt = run_to_end(OrOpt<DistanceMatrix>(d, start, TourKind::closed));
      CHECK(is_tour(two.best(), p.n));
      CHECK(is_tour(oropt.best(), p.n));
      CHECK(two.best_length() == tour_length(d, two.best(), TourKind::closed));
      CHECK(oropt.best_length() == tour_length(d, oropt.best(), TourKind::closed));
      CHECK(two.best_length() >= static_cast<double>(p.optimal));
      CHECK(oropt.best_length() >= static_cast<double>(p.optimal));
      if (p.n <= 60 && s == 0) CHECK(no_improving_reversal(d, two.best(), TourKind::closed));
      two_mean += two.best_length() / static_cast<double>(p.optimal) / starts;
      or_mean += oropt.best_length() / static_cast<double>(p.optimal) / starts;
    }
    CHECK(two_mean < 1.15);
    CHECK(or_mean < 1.10);
    sum_two += two_mean;
    sum_or += or_mean;
    ++count;
  }
  MESSAGE("mean ratio to optimum over " << count << " instances: 2-opt " << sum_two / count
                                        << ", neighbour lists (2-opt, Or-opt, 3-opt) "
                                        << sum_or / count);
  CHECK(sum_two / count < 1.08);
  CHECK(sum_or / count < 1.05);
}

TEST_CASE("greedy plus neighbour-list local search stays within 6% on every TSPLIB instance") {
  double worst = 0;
  for (const Published& p : published()) {
    CAPTURE(p.name);
    const DistanceMatrix d = read_tsplib(kTsplib + p.name + ".tsp").matrix();
    NeighbourLists near(d, 10);
    Tour start = greedy_tour(d, near);
    auto s =
        run_to_end(OrOpt<DistanceMatrix>(d, std::move(near), std::move(start), TourKind::closed));
    REQUIRE(is_tour(s.best(), p.n));
    CHECK(s.best_length() == tour_length(d, s.best(), TourKind::closed));
    const double ratio = s.best_length() / static_cast<double>(p.optimal);
    CHECK(ratio >= 1.0);
    CHECK(ratio < 1.06);
    worst = std::max(worst, ratio);
  }
  MESSAGE("worst ratio to the optimum: " << worst);
}

TEST_CASE("local optima are never shorter than Held-Karp, open and closed, and rarely far above") {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < scaled(200); ++trial) {
    const int n = 2 + static_cast<int>(detail::bounded(rng, 11));
    const DistanceMatrix d = trial % 3 == 0 ? random_weights(n, rng) : random_points(n, rng);
    for (const TourKind kind : {TourKind::open, TourKind::closed}) {
      CAPTURE(n);
      const double opt = held_karp(d, kind).length;
      const Tour start = random_tour(n, rng);
      const auto two = run_to_end(TwoOpt<DistanceMatrix>(d, start, kind));
      CHECK(two.best_length() >= opt - 1e-9);
      CHECK(two.best_length() == doctest::Approx(tour_length(d, two.best(), kind)));
      CHECK(no_improving_reversal(d, two.best(), kind));
      for (const bool segments : {false, true})
        for (const bool three : {false, true}) {
          const auto oropt =
              run_to_end(OrOpt<DistanceMatrix>(d, start, kind, {4, segments, three}));
          CHECK(is_tour(oropt.best(), n));
          CHECK(oropt.best()[0] == 0);
          CHECK(oropt.best_length() >= opt - 1e-9);
          CHECK(oropt.best_length() == doctest::Approx(tour_length(d, oropt.best(), kind)));
        }
    }
  }
}

TEST_CASE("open-tour local search never moves the start city") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < scaled(60); ++trial) {
    const int n = 3 + static_cast<int>(detail::bounded(rng, 60));
    const DistanceMatrix d = random_points(n, rng);
    const int first = static_cast<int>(detail::bounded(rng, static_cast<std::uint64_t>(n)));
    const Tour start = random_tour(n, rng, first);
    TwoOpt<DistanceMatrix> two(d, start, TourKind::open);
    OrOpt<DistanceMatrix> oropt(d, start, TourKind::open);
    while (two.step(1) != Outcome::complete) {
      REQUIRE(two.best()[0] == first);
      REQUIRE(two.best_length() == doctest::Approx(tour_length(d, two.best(), TourKind::open)));
    }
    while (oropt.step(1) != Outcome::complete) {
      REQUIRE(oropt.best()[0] == first);
      REQUIRE(is_tour(oropt.best(), n));
      REQUIRE(oropt.best_length() == doctest::Approx(tour_length(d, oropt.best(), TourKind::open)));
    }
    CHECK(two.best()[0] == first);
    CHECK(oropt.best()[0] == first);
  }
}

TEST_CASE("an open tour's end is free: local search moves it") {
  // Cities on a line at x = 0..10, start 0, initial order 0 10 1 2 .. 9
  // (length 27, ending at 9): the only way to length 10 ends at 10.
  const DistanceMatrix d = DistanceMatrix::from(11, [](int i, int j) { return std::abs(i - j); });
  Tour start{0, 10};
  for (int c = 1; c < 10; ++c) start.push_back(c);
  CHECK(held_karp(d, TourKind::open).length == 10);
  const auto two = run_to_end(TwoOpt<DistanceMatrix>(d, start, TourKind::open));
  const auto oropt = run_to_end(OrOpt<DistanceMatrix>(d, start, TourKind::open));
  CHECK(two.best_length() == 10);
  CHECK(two.best().back() == 10);
  CHECK(oropt.best_length() == 10);
  CHECK(oropt.best().back() == 10);
}

TEST_CASE_TEMPLATE("an interrupted local search resumes to the same tour as an uninterrupted run",
                   Search, TwoOpt<DistanceMatrix>, OrOpt<DistanceMatrix>) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < scaled(20); ++trial) {
    const int n = 5 + static_cast<int>(detail::bounded(rng, 80));
    const DistanceMatrix d = random_points(n, rng);
    const Tour start = random_tour(n, rng);
    for (const TourKind kind : {TourKind::open, TourKind::closed}) {
      Search whole(d, start, kind);
      const auto k1 = detail::bounded(rng, 2 * static_cast<std::uint64_t>(n));
      const auto k2 = detail::bounded(rng, 2 * static_cast<std::uint64_t>(n));
      const Outcome o = whole.step(k1 + k2);
      Search parts(d, start, kind);
      parts.step(k1);
      CHECK(parts.work_done() == std::min<std::uint64_t>(k1, whole.work_done()));
      CHECK(parts.step(k2) == o);
      CHECK(parts.work_done() == whole.work_done());
      CHECK(parts.best() == whole.best());
      CHECK(parts.best_length() == whole.best_length());
      Search ones(d, start, kind);  // one unit at a time, to the end
      while (ones.step(1) != Outcome::complete) {
      }
      const Search all = run_to_end(Search(d, start, kind));
      CHECK(ones.best() == all.best());
      CHECK(ones.work_done() == all.work_done());
    }
  }
}

TEST_CASE("2-opt exchanges never lengthen the tour and step(0) does nothing") {
  std::mt19937_64 rng(13);
  const DistanceMatrix d = random_points(40, rng);
  TwoOpt<DistanceMatrix> s(d, random_tour(40, rng), TourKind::closed);
  CHECK(s.step(0) == Outcome::interrupted);
  CHECK(s.work_done() == 0);
  double last = s.best_length();
  while (s.step(1) == Outcome::interrupted) {
    CHECK(s.best_length() < last);
    last = s.best_length();
  }
  CHECK(s.outcome() == Outcome::complete);
  CHECK(s.step(5) == Outcome::complete);
}

TEST_CASE("nearest neighbour, greedy and random tours are tours from the given start") {
  std::mt19937_64 rng(17);
  for (int n = 1; n < 30; ++n) {
    const DistanceMatrix d = random_points(n, rng);
    const int first = n / 2;
    const Tour nn = nearest_neighbour_tour(d, first);
    const Tour r = random_tour(n, rng, first);
    CHECK(is_tour(nn, n));
    CHECK(is_tour(r, n));
    CHECK(nn[0] == first);
    CHECK(r[0] == first);
    for (std::size_t k = 1; k + 1 < nn.size(); ++k)  // each step goes to the nearest left
      for (std::size_t m = k + 1; m < nn.size(); ++m)
        CHECK(d(nn[k - 1], nn[k]) <= d(nn[k - 1], nn[m]));
  }
  for (int n = 1; n < 200; n += 1 + n / 4) {
    const DistanceMatrix d = random_points(n, rng);
    const int first = n - 1;
    const Tour g = greedy_tour(d, NeighbourLists(d, 5), first);
    CHECK(is_tour(g, n));
    CHECK(g[0] == first);
  }
  std::mt19937_64 a(99), b(99);
  CHECK(random_tour(50, a) == random_tour(50, b));
}

TEST_CASE("on 64x64 Manhattan grids 2-opt local optima average within a few percent of Held-Karp") {
  // The paper (sec. 4.2): within 2% for 10-15 locations, open tours from a
  // fixed start, random initial order.
  std::mt19937_64 rng(2024);
  const int trials = 40;  // cheap even under the sanitizers
  double pooled = 0;
  for (int n = 10; n <= 15; ++n) {
    double ratio = 0;
    for (int t = 0; t < trials; ++t) {
      const DistanceMatrix d = grid_cities(n, rng);
      const double opt = held_karp(d, TourKind::open).length;
      const auto two = run_to_end(TwoOpt<DistanceMatrix>(d, random_tour(n, rng), TourKind::open));
      CHECK(two.best_length() >= opt);
      ratio += two.best_length() / opt / trials;
    }
    MESSAGE("n = " << n << ": mean 2-opt / optimum = " << ratio);
    pooled += ratio / 6;
  }
  MESSAGE("n = 10..15 pooled: " << pooled);
  CHECK(pooled < 1.05);
}
