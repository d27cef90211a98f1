// Every input that once crashed, hung or leaked a fuzzer (fuzz/regressions/
// <target>/*) and the seed corpus the fuzzers start from (scenarios/, the
// Moving AI data) goes through the fuzz entry functions without an escaping
// exception or a broken invariant (those abort, failing the test). Under the
// sanitizer build this also replays them for ASan/UBSan and leaks.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/entries.hpp"

namespace {

namespace fs = std::filesystem;
using Entry = std::function<int(const std::uint8_t*, std::size_t)>;

const fs::path kSource = COURIER_SOURCE_DIR;
const fs::path kData = COURIER_DATA_DIR;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Regular files under `dir` whose names end in one of `suffixes` (all when
// empty), sorted so failures name the same file every run.
std::vector<fs::path> files_under(const fs::path& dir, std::vector<std::string> suffixes = {}) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == ".gitkeep" || name == "README.md") continue;
    const bool wanted =
        suffixes.empty() || std::any_of(suffixes.begin(), suffixes.end(), [&](const auto& s) {
          return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
        });
    if (wanted) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t replay(const Entry& entry, const std::vector<fs::path>& files) {
  for (const fs::path& f : files) {
    CAPTURE(f.string());
    const std::string bytes = read_bytes(f);
    CHECK_NOTHROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
  return files.size();
}

}  // namespace

TEST_CASE("every scenario regression and every YAML seed loads or fails with an InputError") {
  replay(courier::fuzz::fuzz_scenario, files_under(kSource / "fuzz/regressions/scenario"));
  // The seed corpus: the shipped scenarios and profiles.
  CHECK(replay(courier::fuzz::fuzz_scenario, files_under(kSource / "scenarios", {".yaml"})) >= 10);
}

TEST_CASE("every profile regression and every YAML seed loads or fails with an InputError") {
  replay(courier::fuzz::fuzz_profile, files_under(kSource / "fuzz/regressions/profile"));
  CHECK(replay(courier::fuzz::fuzz_profile, files_under(kSource / "scenarios", {".yaml"})) >= 10);
}

TEST_CASE("every map regression and every map and scen seed parses or fails with an InputError") {
  replay(courier::fuzz::fuzz_map, files_under(kSource / "fuzz/regressions/map"));
  CHECK(replay(courier::fuzz::fuzz_map, files_under(kSource / "scenarios/maps", {".map"})) >= 1);
  // The Moving AI data, maps and problem lists alike (each also fed to the other parser).
  CHECK(replay(courier::fuzz::fuzz_map, files_under(kData / "movingai", {".map", ".scen"})) >= 10);
}

TEST_CASE("the fuzz entries reject what they must without escaping exceptions") {
  // Sanity of the harness itself: bad bytes are InputErrors, caught inside.
  const std::string bad = "world: [unclosed\n";
  const auto* p = reinterpret_cast<const std::uint8_t*>(bad.data());
  CHECK(courier::fuzz::fuzz_scenario(p, bad.size()) == 0);
  CHECK(courier::fuzz::fuzz_profile(p, bad.size()) == 0);
  CHECK(courier::fuzz::fuzz_map(p, bad.size()) == 0);
  CHECK(courier::fuzz::fuzz_scenario(nullptr, 0) == 0);
}
