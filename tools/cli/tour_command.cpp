// courier tour FILE.tsp [--method two-opt|or-opt|exact] [--seed N] [--json]
// A closed tour of a TSPLIB instance, measured with TSPLIB's own distances.
#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <random>

#include "planners/held_karp.hpp"
#include "planners/or_opt.hpp"
#include "planners/two_opt.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/json.hpp"
#include "tools/scenario/tsplib.hpp"

namespace courier {
namespace {

// Held-Karp is O(2^n n^2) time and O(2^n n) memory: 16 cities is instant.
constexpr int kMaxExactCities = 16;

struct TourOptions {
  std::string file;
  std::string method = "two-opt";
  std::uint64_t seed = 1;
  bool json = false;
};

void run_tour(const TourOptions& o, Streams io) {
  const TsplibInstance instance = read_tsplib(o.file);
  const DistanceMatrix d = instance.matrix();
  const int n = d.size();
  if (n < 1) throw InputError(o.file, 0, 0, "the instance has no cities");
  Tour tour;
  std::uint64_t work = 0;
  const auto started = std::chrono::steady_clock::now();
  if (o.method == "exact") {
    if (n > kMaxExactCities)
      throw InputError(o.file, 0, 0,
                       fmt::format("--method exact handles at most {} cities (Held-Karp); this "
                                   "instance has {}",
                                   kMaxExactCities, n));
    tour = held_karp(d, TourKind::closed).tour;
  } else if (o.method == "two-opt") {
    // The paper's algorithm: best-improvement 2-opt from a random tour.
    std::mt19937_64 rng(o.seed);
    TwoOpt<DistanceMatrix> search(d, random_tour(n, rng), TourKind::closed);
    search.step(std::numeric_limits<std::uint64_t>::max());
    tour = search.best();
    work = search.work_done();
  } else {
    // Neighbour lists, don't-look bits, Or-opt and 3-opt moves from a greedy tour.
    const NeighbourLists near(d, std::min(10, std::max(1, n - 1)));
    OrOpt<DistanceMatrix> search(d, near, greedy_tour(d, near), TourKind::closed);
    search.step(std::numeric_limits<std::uint64_t>::max());
    tour = search.best();
    work = search.work_done();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::int64_t length = 0;
  for (int i = 0; i < n; ++i) length += instance.distance(tour[i], tour[(i + 1) % n]);

  // The gap to the published optimum, when the instance is TSPLIB's own.
  const std::optional<std::int64_t> optimum = published_optimum(instance);
  const double gap =
      optimum && *optimum > 0 ? static_cast<double>(length - *optimum) / *optimum : 0.0;

  if (o.json) {
    Json j{{"name", instance.name()}, {"cities", n},   {"method", o.method},
           {"length", length},        {"moves", work}, {"tour", tour}};
    if (optimum) {
      j["optimum"] = *optimum;
      j["gap"] = gap;
    }
    io.out << dump_checked(j, o.file) << '\n';
    return;
  }
  io.out << fmt::format("{} ({} cities): {} tour of length {} ({} moves, {:.3f} s)\n",
                        instance.name(), n, o.method, length, work, seconds);
  if (optimum)
    io.out << fmt::format("published optimum {} (TSPLIB): gap {:+.2f}% (length / optimum - 1)\n",
                          *optimum, 100 * gap);
  io.out << "tour:";
  for (int city : tour) io.out << ' ' << city;
  io.out << '\n';
}

}  // namespace

void add_tour_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<TourOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tour", "Find a closed tour of a TSPLIB instance (cities numbered from 0 in file order)");
  cmd->add_option("file", o->file, "TSPLIB .tsp file (EUC_2D, CEIL_2D, ATT, GEO, EXPLICIT, ...)")
      ->required()
      ->type_name("FILE");
  const std::vector<std::string> methods{"two-opt", "or-opt", "exact"};
  cmd->add_option("--method", o->method,
                  "two-opt: the paper's best-improvement 2-opt from a random tour; or-opt: "
                  "neighbour lists with Or-opt and 3-opt moves from a greedy tour; exact: "
                  "Held-Karp (at most 16 cities)")
      ->check(one_of(methods))
      ->type_name(choices(methods));
  cmd->add_option("--seed", o->seed, "Seed of the random initial tour (two-opt)")->type_name("N");
  cmd->add_flag("--json", o->json,
                "Print {name, cities, method, length, moves, tour} as JSON, with optimum and gap "
                "(length / optimum - 1) when TSPLIB publishes the instance's optimum");
  cmd->callback([o, io] { run_tour(*o, io); });
}

}  // namespace courier
