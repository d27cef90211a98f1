// The kernel's event rate on the hold model, beside a bare std::priority_queue.
//
// Hold model (Jones 1986, "An empirical comparison of priority-queue and
// event-set implementations"): the queue holds n events; each event, when it
// runs, schedules one successor at now + delay, so the size stays n. Both
// loops draw the same delays (uniform in [0, 1), precomputed from a seeded
// mt19937_64 so that drawing costs the same in both and stays out of the
// comparison) and break ties by insertion number.
//
// Reported: events/s (counter "events", a rate). Target: Simulation >= 0.7x
// the bare loop at n = 1e3 and n = 1e6.
#include <cstddef>
#include <cstdint>
#include <queue>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim/simulation.hpp"

namespace {

// A ring of 2^16 precomputed delays in [0, 1).
class Delays {
 public:
  explicit Delays(std::uint64_t seed) : values_(kSize) {
    std::mt19937_64 engine(seed);
    for (double& v : values_) v = static_cast<double>(engine() >> 11) * 0x1p-53;
  }
  double next() { return values_[next_++ & (kSize - 1)]; }

 private:
  static constexpr std::size_t kSize = std::size_t{1} << 16;
  std::vector<double> values_;
  std::size_t next_ = 0;
};

constexpr std::uint64_t kSeed = 20260214;

// The bare loop: (time, insertion number) keys in a binary heap, no handlers.
void bare_priority_queue(benchmark::State& state) {
  struct Entry {
    double time;
    std::uint64_t seq;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.time != b.time ? a.time > b.time : a.seq > b.seq;
    }
  };
  const auto n = static_cast<std::size_t>(state.range(0));
  Delays delays(kSeed);
  std::vector<Entry> storage;
  storage.reserve(n + 1);
  std::priority_queue<Entry, std::vector<Entry>, Later> queue(Later{}, std::move(storage));
  std::uint64_t seq = 0;
  for (std::size_t i = 0; i < n; ++i) queue.push({delays.next(), seq++});
  double now = 0;
  for (auto _ : state) {
    const Entry e = queue.top();
    queue.pop();
    now = e.time;
    queue.push({now + delays.next(), seq++});
  }
  benchmark::DoNotOptimize(now);
  state.counters["events"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The kernel: each handler schedules its successor through Simulation.
struct Hold {
  Delays* delays;
  void operator()(courier::Simulation& sim) const { sim.schedule_in(delays->next(), 0, *this); }
};

void simulation_hold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Delays delays(kSeed);
  courier::Simulation sim;
  for (std::size_t i = 0; i < n; ++i) sim.schedule_at(delays.next(), 0, Hold{&delays});
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  benchmark::DoNotOptimize(sim.now());
  state.counters["events"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(bare_priority_queue)->Arg(1000)->Arg(1000000);
BENCHMARK(simulation_hold)->Arg(1000)->Arg(1000000);
