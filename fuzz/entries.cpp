#include "fuzz/entries.hpp"

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "sim/input_error.hpp"
#include "sim/map_file.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier::fuzz {
namespace {

// Not assert(): must also fire in Release (the regression test's CI build).
void fuzz_check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
  std::abort();
}

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

void check_world(const Scenario& s, const World& w) {
  const Grid& g = w.grid;
  fuzz_check(g.width() == s.world->width && g.height() == s.world->height, "world size");
  fuzz_check(g.free(w.start), "start is free");
  std::set<Cell> seen{w.start};
  for (const Cell c : w.deliveries) {
    fuzz_check(g.free(c), "delivery is free");
    fuzz_check(seen.insert(c).second, "locations are distinct");
  }
  if (s.start) fuzz_check(w.start == s.start->cell, "given start kept");
  if (s.delivery_cells.empty()) {
    fuzz_check(w.deliveries.size() == static_cast<std::size_t>(s.delivery_count),
               "delivery count kept");
  } else {
    fuzz_check(w.deliveries.size() == s.delivery_cells.size(), "given deliveries kept");
    for (std::size_t i = 0; i < w.deliveries.size(); ++i)
      fuzz_check(w.deliveries[i] == s.delivery_cells[i].cell, "given delivery kept");
  }
}

}  // namespace

int fuzz_scenario(const std::uint8_t* data, std::size_t size) {
  try {
    const Scenario s = parse_scenario(text_of(data, size), "fuzz.yaml");
    if (s.abstract()) {
      fuzz_check(!s.legs.empty(), "abstract scenario has legs");
      return 0;
    }
    // Map scenarios name files on disk; the map target fuzzes the parser.
    const WorldSpec& spec = *s.world;
    const long long cells = static_cast<long long>(spec.width) * spec.height;
    if (!spec.map_file.empty() || cells > kMaxFuzzWorldCells ||
        s.delivery_count > kMaxFuzzWorldCells)
      return 0;
    check_world(s, build_world(s));
  } catch (const InputError&) {
  }
  return 0;
}

int fuzz_profile(const std::uint8_t* data, std::size_t size) {
  try {
    const ProfileFile p = parse_profile_file(text_of(data, size), "fuzz-profile.yaml");
    for (const auto& [n, kappa] : p.kappa) fuzz_check(n >= 1 && kappa > 0, "kappa table entry");
  } catch (const InputError&) {
  }
  return 0;
}

int fuzz_map(const std::uint8_t* data, std::size_t size) {
  const std::string text = text_of(data, size);
  try {
    const Grid g = parse_map(text, "fuzz.map");
    fuzz_check(g.width() >= 1 && g.height() >= 1, "map is not empty");
    fuzz_check(parse_map(format_map(g), "formatted.map") == g, "format_map round trip");
  } catch (const InputError&) {
  }
  try {
    for (const ScenProblem& p : parse_scen(text, "fuzz.scen")) {
      const auto inside = [&](Cell c) {
        return c.x >= 0 && c.y >= 0 && c.x < p.width && c.y < p.height;
      };
      fuzz_check(inside(p.start) && inside(p.goal), "scen cells inside the map");
      fuzz_check(p.optimal_length >= 0, "scen optimal length non-negative");
    }
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace courier::fuzz
