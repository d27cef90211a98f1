// The anytime contract (planners/anytime.hpp), checked once over every
// AnytimeAlgorithm in planners/: A* on random grids (against BFS), with the
// Manhattan heuristic and with the landmark bound (sim/alt_planner.hpp), 2-opt
// and Or-opt on random point sets. Each property is a TEST_CASE_TEMPLATE; what
// differs between the algorithms (the instance, what "valid" and "no worse"
// mean) is in a small Fixture per type.
//
// Resumability is checked against a reference trajectory: the algorithm
// driven one unit at a time, its full observable state recorded after every
// call. By the contract, any run that has asked for t units in total, however
// split, must be in exactly (bit for bit) the state of the reference after t
// calls, so state lost or changed between calls shows up as a mismatch.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "planners/anytime.hpp"
#include "planners/astar.hpp"
#include "planners/or_opt.hpp"
#include "planners/tour.hpp"
#include "planners/two_opt.hpp"
#include "sim/alt_planner.hpp"
#include "sim/bfs.hpp"
#include "sim/grid.hpp"
#include "sim/grid_environment.hpp"
#include "sim/landmarks.hpp"

namespace {

using namespace courier;

// Counts shrink up to 10x under the sanitizers (tools/test sets this).
int scaled(int count) {
  const char* s = std::getenv("COURIER_SANITIZED");
  return s && std::string(s) == "1" ? std::max(1, count / 10) : count;
}

std::uint64_t below(std::mt19937_64& rng, std::uint64_t bound) {
  return detail::bounded(rng, bound);
}

template <class C>
std::uint64_t bits(C c) {
  if constexpr (std::is_floating_point_v<C>)
    return std::bit_cast<std::uint64_t>(static_cast<double>(c));
  else
    return static_cast<std::uint64_t>(c);
}

// Everything an algorithm lets us observe, compared bit for bit.
template <AnytimeAlgorithm T>
struct Snapshot {
  Outcome outcome;
  bool done;
  std::uint64_t work;
  std::remove_cvref_t<decltype(std::declval<const T&>().best())> best;
  std::remove_cvref_t<decltype(std::declval<const T&>().best_cost())> cost;
  std::vector<std::uint64_t> internals;  // type-specific counters (Fixture<T>::internals)

  friend bool operator==(const Snapshot& x, const Snapshot& y) {
    return x.outcome == y.outcome && x.done == y.done && x.work == y.work && x.best == y.best &&
           bits(x.cost) == bits(y.cost) && x.internals == y.internals;
  }
  friend std::ostream& operator<<(std::ostream& os, const Snapshot& s) {
    return os << "{" << to_string(s.outcome) << ", work " << s.work << ", cost " << s.cost
              << ", |best| " << s.best.size() << "}";
  }
};

// One random instance per seed, and the algorithm over it. A fixture owns
// what its algorithm points to, so it is neither copied nor moved.
template <class T>
struct Fixture;

// A* on a 40 x 24 grid (three 16 x 16 tiles wide), about 30% blocked, so
// that some goals are unreachable (exhausted); every eighth instance has a
// blocked start (invalid). `Search` is GridAStar (Manhattan) or AltAStar
// (6 landmarks attached to the environment: goals off their component get
// Manhattan).
template <class Search>
struct GridFixture {
  static constexpr bool kAlt = std::is_same_v<Search, AltAStar>;
  Grid grid{40, 24};
  GridEnvironment env{grid};  // rebuilt once the grid is drawn
  Cell start, goal;
  std::vector<int> from_start;  // BFS distances, by Grid::index

  explicit GridFixture(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) grid.set_blocked({x, y}, below(rng, 10) < 3);
    const auto random_cell = [&] {
      return Cell{static_cast<int>(below(rng, 40)), static_cast<int>(below(rng, 24))};
    };
    do start = random_cell();
    while (grid.blocked(start));
    do goal = random_cell();
    while (grid.blocked(goal));
    if (seed % 8 == 7) grid.set_blocked(start, true);
    env = GridEnvironment(grid);
    if constexpr (kAlt) env.attach_landmarks(std::make_shared<const Landmarks>(grid, 6));
    from_start = bfs_distances(grid, start);
  }
  GridFixture(const GridFixture&) = delete;
  GridFixture& operator=(const GridFixture&) = delete;

  Search make() const { return Search(env, start, goal); }
  static constexpr std::uint64_t kMaxBudget = 40;
  static std::vector<std::uint64_t> internals(const Search& s) {
    return {s.generated(), s.open_size(), s.memory_bytes()};
  }
  int bfs(Cell c) const { return from_start[grid.index(c)]; }
  int h(Cell c) const {
    if constexpr (kAlt)
      return env.landmarks()->lower_bound(c, goal);
    else
      return manhattan(c, goal);
  }

  // A path from the start, as short as any to where it ends, and optimal
  // once complete.
  void check_answer(const Snapshot<Search>& s) const {
    constexpr auto kNone = std::numeric_limits<GridEnvironment::Cost>::max();
    if (s.outcome == Outcome::invalid || s.outcome == Outcome::exhausted) {
      CHECK(s.best.empty());
      CHECK(s.cost == kNone);
      CHECK(s.outcome == (grid.blocked(start) ? Outcome::invalid : Outcome::exhausted));
      if (s.outcome == Outcome::exhausted) CHECK(bfs(goal) == -1);
      return;
    }
    REQUIRE(!s.best.empty());
    CHECK(s.best.front() == start);
    for (std::size_t i = 0; i < s.best.size(); ++i) {
      CHECK(grid.free(s.best[i]));
      if (i > 0) CHECK(manhattan(s.best[i - 1], s.best[i]) == 1);
    }
    const Cell end = s.best.back();
    CHECK(s.cost == static_cast<int>(s.best.size()) - 1);
    if (s.outcome == Outcome::complete) CHECK(end == goal);
    if (end == goal)
      CHECK(s.cost >= bfs(goal));  // reached, not yet proved optimal
    else
      CHECK(s.cost == bfs(end));  // the open list's head: g is optimal
    if (s.outcome == Outcome::complete) CHECK(s.cost == bfs(goal));
  }
  // No worse: the lower bound g + h on the goal's cost never falls; once
  // the goal is reached it stays reached and its cost never rises; once
  // complete the path never changes.
  void check_progress(const Snapshot<Search>& before, const Snapshot<Search>& after) const {
    if (before.best.empty() || after.best.empty()) return;
    const bool reached_before = before.best.back() == goal;
    const bool reached_after = after.best.back() == goal;
    if (reached_before) {
      CHECK(reached_after);
      CHECK(after.cost <= before.cost);
    } else if (!reached_after) {
      CHECK(after.cost + h(after.best.back()) >= before.cost + h(before.best.back()));
    }
    if (before.outcome == Outcome::complete) CHECK(after.best == before.best);
  }
};

template <>
struct Fixture<GridAStar> : GridFixture<GridAStar> {
  using GridFixture::GridFixture;
};
template <>
struct Fixture<AltAStar> : GridFixture<AltAStar> {
  using GridFixture::GridFixture;
};

// Random points in a 100 x 100 square, 8..60 of them, from a random tour,
// open for even seeds and closed for odd ones.
struct TourInstance {
  int n;
  DistanceMatrix d;
  Tour start;
  TourKind kind;

  explicit TourInstance(std::uint64_t seed) : n(8 + static_cast<int>(seed * 7 % 53)) {
    std::mt19937_64 rng(seed);
    std::vector<Point> p;
    for (int k = 0; k < n; ++k)
      p.push_back({static_cast<double>(rng() >> 11) * 0x1p-53 * 100,
                   static_cast<double>(rng() >> 11) * 0x1p-53 * 100});
    d = DistanceMatrix::from(n, EuclideanPoints(p));
    start = random_tour(n, rng);
    kind = seed % 2 == 0 ? TourKind::open : TourKind::closed;
  }
  TourInstance(const TourInstance&) = delete;
  TourInstance& operator=(const TourInstance&) = delete;

  // A tour of every city from the same first city, as long as best_cost().
  template <class T>
  void check_answer(const Snapshot<T>& s) const {
    REQUIRE(is_tour(s.best, n));
    CHECK(s.best.front() == start.front());
    const double length = tour_length(d, s.best, kind);
    CHECK(s.cost == doctest::Approx(length).epsilon(1e-9));
  }
  // No worse: never longer. best_cost() may rise by a few ulps on the step
  // that completes the run, which replaces the sum of the moves' deltas by a
  // fresh tour_length (planners' "drop rounding drift"), hence 1e-12.
  template <class T>
  void check_progress(const Snapshot<T>& before, const Snapshot<T>& after) const {
    CHECK(tour_length(d, after.best, kind) <= tour_length(d, before.best, kind));
    CHECK(after.cost <= before.cost * (1 + 1e-12));
  }
};

template <>
struct Fixture<TwoOpt<DistanceMatrix>> : TourInstance {
  using TourInstance::TourInstance;
  TwoOpt<DistanceMatrix> make() const { return {d, start, kind}; }
  static constexpr std::uint64_t kMaxBudget = 6;
  static std::vector<std::uint64_t> internals(const TwoOpt<DistanceMatrix>& s) {
    return {bits(s.best_length())};
  }
};

template <>
struct Fixture<OrOpt<DistanceMatrix>> : TourInstance {
  using TourInstance::TourInstance;
  OrOpt<DistanceMatrix> make() const { return {d, start, kind}; }
  static constexpr std::uint64_t kMaxBudget = 12;
  static std::vector<std::uint64_t> internals(const OrOpt<DistanceMatrix>& s) {
    return {bits(s.best_length())};
  }
};

static_assert(AnytimeAlgorithm<GridAStar>);
static_assert(AnytimeAlgorithm<AltAStar>);

template <class T>
Snapshot<T> snapshot(const T& a) {
  return {a.outcome(), a.done(), a.work_done(), a.best(), a.best_cost(), Fixture<T>::internals(a)};
}

// The reference: states after 0, 1, 2, ... calls of step(1), up to the
// first done one. A run that asked for t units in total must be in state
// at(t).
template <class T>
struct Trajectory {
  std::vector<Snapshot<T>> states;
  explicit Trajectory(const Fixture<T>& fx) {
    T a = fx.make();
    states.push_back(snapshot(a));
    while (!a.done()) {
      a.step(1);
      states.push_back(snapshot(a));
      REQUIRE(states.size() < 100000);
    }
  }
  const Snapshot<T>& at(std::uint64_t asked) const {
    return states[std::min<std::uint64_t>(asked, states.size() - 1)];
  }
};

constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

#define ALGORITHMS GridAStar, AltAStar, TwoOpt<DistanceMatrix>, OrOpt<DistanceMatrix>

TEST_CASE_TEMPLATE("resuming: b1 then b2 gives bit for bit what b1 + b2 at once gives", T,
                   ALGORITHMS) {
  for (int seed = 1; seed <= scaled(40); ++seed) {
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    const Trajectory<T> reference(fx);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 1000);
    const std::uint64_t total = reference.states.size() - 1;
    for (int trial = 0; trial < 4; ++trial) {
      const std::uint64_t b1 = below(rng, total + 2), b2 = below(rng, total + 2);
      INFO("seed ", seed, ", b1 ", b1, ", b2 ", b2);
      T whole = fx.make();
      whole.step(b1 + b2);
      T parts = fx.make();
      parts.step(b1);
      CHECK(snapshot(parts) == reference.at(b1));
      parts.step(b2);
      CHECK(snapshot(parts) == snapshot(whole));
      CHECK(snapshot(whole) == reference.at(b1 + b2));
    }
    // Random chunks to the end, checked against the reference after each.
    for (int trial = 0; trial < 3; ++trial) {
      T a = fx.make();
      std::uint64_t asked = 0;
      while (!a.done()) {
        const std::uint64_t b = below(rng, Fixture<T>::kMaxBudget + 1);
        a.step(b);
        asked += b;
        INFO("seed ", seed, ", asked ", asked);
        REQUIRE(snapshot(a) == reference.at(asked));
      }
    }
  }
}

TEST_CASE_TEMPLATE("quality: the answer is valid and never gets worse as work is added", T,
                   ALGORITHMS) {
  for (int seed = 1; seed <= scaled(40); ++seed) {
    INFO("seed ", seed);
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    const Trajectory<T> reference(fx);
    for (std::size_t k = 0; k < reference.states.size(); ++k) {
      INFO("after ", k, " units asked");
      fx.check_answer(reference.states[k]);
      if (k > 0) fx.check_progress(reference.states[k - 1], reference.states[k]);
    }
    // The same over uneven chunks, and from the first state to the last.
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    T a = fx.make();
    Snapshot<T> last = snapshot(a);
    while (!a.done()) {
      a.step(below(rng, Fixture<T>::kMaxBudget + 1));
      const Snapshot<T> now = snapshot(a);
      fx.check_answer(now);
      fx.check_progress(last, now);
      last = now;
    }
    fx.check_progress(reference.states.front(), reference.states.back());
  }
}

TEST_CASE_TEMPLATE("a zero budget does no work, before, during and after the run", T, ALGORITHMS) {
  for (int seed = 1; seed <= scaled(40); ++seed) {
    INFO("seed ", seed);
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    T a = fx.make();
    for (int round = 0; round < 100; ++round) {
      const Snapshot<T> before = snapshot(a);
      CHECK(a.step(0) == before.outcome);
      CHECK(snapshot(a) == before);
      if (a.done()) break;
      a.step(below(rng, Fixture<T>::kMaxBudget + 1));
    }
  }
}

TEST_CASE_TEMPLATE("once done, more budget changes nothing", T, ALGORITHMS) {
  for (int seed = 1; seed <= scaled(40); ++seed) {
    INFO("seed ", seed);
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    T a = fx.make();
    a.step(kNoLimit);
    REQUIRE(a.done());
    const Snapshot<T> end = snapshot(a);
    CHECK(end.outcome != Outcome::interrupted);
    for (const std::uint64_t b :
         {std::uint64_t{1}, std::uint64_t{7}, std::uint64_t{1000}, kNoLimit}) {
      CHECK(a.step(b) == end.outcome);
      CHECK(snapshot(a) == end);
    }
  }
}

TEST_CASE_TEMPLATE("work counted equals work asked, unless the run ended first", T, ALGORITHMS) {
  for (int seed = 1; seed <= scaled(40); ++seed) {
    INFO("seed ", seed);
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) + 77);
    T a = fx.make();
    CHECK(a.work_done() == 0);
    while (!a.done()) {
      const std::uint64_t before = a.work_done();
      const std::uint64_t b = below(rng, Fixture<T>::kMaxBudget + 1);
      const Outcome o = a.step(b);
      CHECK(o == a.outcome());
      CHECK(a.done() == (o != Outcome::interrupted));
      const std::uint64_t did = a.work_done() - before;
      INFO("asked ", b, ", did ", did);
      if (a.done())
        CHECK(did <= b);
      else
        CHECK(did == b);
    }
  }
}

// The fixtures do reach every way an A* run can end.
TEST_CASE_TEMPLATE("the A* fixtures cover complete, exhausted and invalid runs", T, GridAStar,
                   AltAStar) {
  int complete = 0, exhausted = 0, invalid = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    const Fixture<T> fx(static_cast<std::uint64_t>(seed));
    T a = fx.make();
    const Outcome o = a.step(kNoLimit);
    complete += o == Outcome::complete;
    exhausted += o == Outcome::exhausted;
    invalid += o == Outcome::invalid;
  }
  CHECK(complete > 0);
  CHECK(exhausted > 0);
  CHECK(invalid > 0);
}

}  // namespace
