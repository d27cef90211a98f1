// Tour improvement on random uniform points in the unit square (closed tours,
// unrounded Euclidean distances): the paper's best-improvement 2-opt beside
// neighbour-list local search (OrOpt), in the same run.
//
// Counters: len/opt = tour length / expected optimum, the reference being
// 0.7306 sqrt(n A) at n = 1,000 and 0.7124 sqrt(n A) (the large-n constant)
// at 10,000, which is about 0.8% stricter than the finite-n value there;
// moves = exchanges or applied moves; s_to_match = seconds until the tour is
// no longer than the best-improvement 2-opt local optimum at n = 1,000 from
// the same kind of start (random order); match/2opt = that time over the
// best-improvement run's time. Times are processor seconds (std::clock).
//
// At n = 10,000 best-improvement 2-opt costs O(n^2) per exchange and needs
// about 1.3 n exchanges from a random order: hours. It is therefore run for a
// fixed number of exchanges; est_s = seconds per exchange x (exchanges per
// city measured at n = 1,000 in this run) x n, an extrapolation that assumes
// the number of exchanges grows linearly with n (the paper's (0.61n - 2)^1.1
// suggests slightly faster, so the estimate is if anything low).
#include <benchmark/benchmark.h>

#include <cassert>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <random>
#include <vector>

#include "planners/or_opt.hpp"
#include "planners/tour.hpp"
#include "planners/two_opt.hpp"

namespace {

using courier::EuclideanPoints;
using courier::Outcome;
using courier::Tour;
using courier::TourKind;

// Processor time of this process: the machine running the benchmarks may be
// shared, and every algorithm here is single-threaded.
struct Clock {
  using time_point = double;
  static double now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
};

EuclideanPoints uniform_points(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<courier::Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    q.x = static_cast<double>(rng() >> 11) * 0x1p-53;
    q.y = static_cast<double>(rng() >> 11) * 0x1p-53;
  }
  return EuclideanPoints(std::move(p));
}

double expected_optimum(int n) {  // unit square, A = 1
  return (n <= 1000 ? 0.7306 : 0.7124) * std::sqrt(static_cast<double>(n));
}

double seconds_since(Clock::time_point t) { return Clock::now() - t; }

Tour random_order(int n) {
  std::mt19937_64 rng(7);
  return courier::random_tour(n, rng);
}

// The best-improvement 2-opt local optimum at n = 1,000 from a random order:
// length ratio, exchanges per city and seconds, kept for the other rows.
struct Reference {
  double ratio = 0, exchanges_per_city = 0, seconds = 0;
};

Reference run_best_improvement_1000() {
  const EuclideanPoints d = uniform_points(1000, 1);
  const auto start = Clock::now();
  courier::TwoOpt<EuclideanPoints> s(d, random_order(1000), TourKind::closed);
  while (s.step(64) != Outcome::complete) {
  }
  return {s.best_length() / expected_optimum(1000), static_cast<double>(s.work_done()) / 1000,
          seconds_since(start)};
}

const Reference& reference() {
  static const Reference r = run_best_improvement_1000();
  return r;
}

// The paper's algorithm, run to a local optimum (n = 1,000).
void BM_BestImprovement2opt(benchmark::State& state) {
  Reference r;
  for (auto _ : state) r = run_best_improvement_1000();
  state.counters["len/opt"] = r.ratio;
  state.counters["moves"] = r.exchanges_per_city * 1000;
  state.counters["seconds"] = r.seconds;
}
BENCHMARK(BM_BestImprovement2opt)->Unit(benchmark::kSecond)->Iterations(1);

// Seconds per best-improvement exchange at n = 10,000, over the first few
// exchanges from a random order (each scans all n(n-3)/2 pairs).
double seconds_per_exchange_10000() {
  static const double s = [] {
    const EuclideanPoints d = uniform_points(10000, 1);
    courier::TwoOpt<EuclideanPoints> two(d, random_order(10000), TourKind::closed);
    const auto t = Clock::now();
    two.step(6);
    return seconds_since(t) / static_cast<double>(two.work_done());
  }();
  return s;
}

// The paper's algorithm at n = 10,000: a few exchanges, and the estimate.
void BM_BestImprovement2optFixed(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(seconds_per_exchange_10000());
  state.counters["s/exchange"] = seconds_per_exchange_10000();
  state.counters["est_moves"] = reference().exchanges_per_city * 10000;
  state.counters["est_s"] = seconds_per_exchange_10000() * reference().exchanges_per_city * 10000;
}
BENCHMARK(BM_BestImprovement2optFixed)->Unit(benchmark::kSecond)->Iterations(1);

// Neighbour-list local search from a greedy (or random) start; the time
// includes building the neighbour lists and the start.
enum Config { two_opt_random, two_opt, or_opt, or_opt_3opt };

void BM_NeighbourListSearch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto config = static_cast<Config>(state.range(1));
  const EuclideanPoints d = uniform_points(n, 1);
  assert(n == 1000 || n == 10000);
  const double target = reference().ratio * expected_optimum(n);
  const courier::OrOpt<EuclideanPoints>::Options options{10, config >= or_opt,
                                                         config == or_opt_3opt};
  double ratio = 0, to_match = -1, seconds = 0;
  std::uint64_t moves = 0;
  for (auto _ : state) {
    const auto t = Clock::now();
    courier::NeighbourLists near(d, options.neighbours);
    Tour initial = config == two_opt_random ? random_order(n) : courier::greedy_tour(d, near);
    courier::OrOpt<EuclideanPoints> s(d, std::move(near), std::move(initial), TourKind::closed,
                                      options);
    to_match = -1;
    do {
      if (to_match < 0 && s.best_length() <= target) to_match = seconds_since(t);
    } while (s.step(32) != Outcome::complete);
    if (to_match < 0 && s.best_length() <= target) to_match = seconds_since(t);
    seconds = seconds_since(t);
    ratio = s.best_length() / expected_optimum(n);
    moves = s.work_done();
  }
  constexpr const char* names[] = {"random start, 2-opt", "greedy, 2-opt", "greedy, 2-opt+Or-opt",
                                   "greedy, 2-opt+Or-opt+3-opt"};
  state.SetLabel(names[config]);
  state.counters["len/opt"] = ratio;
  state.counters["moves"] = static_cast<double>(moves);
  state.counters["seconds"] = seconds;
  state.counters["s_to_match"] = to_match;
  const double reference_seconds =
      n == 1000 ? reference().seconds
                : seconds_per_exchange_10000() * reference().exchanges_per_city * n;
  state.counters["match/2opt"] = to_match < 0 ? -1 : to_match / reference_seconds;
}
BENCHMARK(BM_NeighbourListSearch)
    ->ArgsProduct({{1000}, {two_opt_random, two_opt, or_opt, or_opt_3opt}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourListSearch)
    ->ArgsProduct({{10000}, {two_opt_random, two_opt, or_opt, or_opt_3opt}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
