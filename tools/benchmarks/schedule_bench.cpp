// Deliberation scheduling benchmarks: Sched-1 is linear in the number of
// legs k for both profile forms, Pr-III quadratic in n.
//   build/.../tools/benchmarks/schedule_bench
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/pr3.hpp"
#include "scheduling/sched1.hpp"

namespace {

using namespace courier::scheduling;

std::vector<double> legs_of(std::size_t k) {
  std::mt19937_64 engine(42);
  std::vector<double> legs(k);
  for (double& d : legs) d = 10 + static_cast<double>(engine() >> 11) * 0x1p-53 * 70;
  return legs;
}

// The paper's profile, c = 4 (planning pays) and c = 0.5 (it hardly does).
const PathProfile kPaperFast = PathProfile::paper(1, 3, 0.5, 1);
const PathProfile kPaperSlow = PathProfile::paper(1, 3, 4, 1);
// docs/model.md's example of a calibrated convex profile (slopes 0.76 .. 0.024).
const PathProfile kConvex =
    PathProfile::piecewise({{0, 2.34}, {0.5, 1.96}, {1, 1.71}, {3, 1.39}, {17, 1.05}});
// The same shape with planning 20x cheaper (first slope 15).
const PathProfile kConvexFast =
    PathProfile::piecewise({{0, 2.34}, {0.025, 1.96}, {0.05, 1.71}, {0.15, 1.39}, {0.85, 1.05}});

void run_sched1(benchmark::State& state, const PathProfile& profile) {
  const std::vector<double> legs = legs_of(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sched1(profile, legs).predicted_completion);
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_sched1_paper_c4(benchmark::State& s) { run_sched1(s, kPaperFast); }
void BM_sched1_paper_c05(benchmark::State& s) { run_sched1(s, kPaperSlow); }
void BM_sched1_convex(benchmark::State& s) { run_sched1(s, kConvex); }
void BM_sched1_convex_fast(benchmark::State& s) { run_sched1(s, kConvexFast); }

void BM_pr3_paper(benchmark::State& state) {
  const std::vector<double> legs = legs_of(static_cast<std::size_t>(state.range(0)));
  double total = 0;
  for (double d : legs) total += d;
  const TourProfile tour(0.6 * total, 0.29, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(pr3(kPaperFast, legs, tour).predicted_completion);
  state.SetComplexityN(state.range(0));
}

}  // namespace

BENCHMARK(BM_sched1_paper_c4)
    ->Arg(1000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_sched1_paper_c05)
    ->Arg(1000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_sched1_convex)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_sched1_convex_fast)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_pr3_paper)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNSquared);
