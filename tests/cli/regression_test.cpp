// The regression set: each scenarios/regression/*.yaml run gives exactly its
// pinned output (and the traced ones, arena and the closed loops pr1-cl and
// pr1-dp, their pinned traces), byte for byte.
// A difference means behaviour changed: if deliberately, regenerate with
// tools/update-golden and say why in the commit.
#include <doctest/doctest.h>

#include <fmt/format.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"
#include "tools/cli/app.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/io/file_cache.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

using courier::testing::read_file;

const std::filesystem::path kDir =
    std::filesystem::path(COURIER_SOURCE_DIR) / "scenarios/regression";

std::string run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  std::vector<std::string> argv{"courier"};
  argv.insert(argv.end(), args.begin(), args.end());
  const int status = courier::courier_main(argv, out, err);
  REQUIRE_MESSAGE(status == 0, err.str());
  return out.str();
}

// The regression set, exactly: a scenario that went missing, or one added
// without being listed here, fails.
const std::vector<std::string> kScenarios{"arena", "carry-over", "greedy", "none", "plan-first",
                                          "pr1",   "pr1-cl",     "pr1-dp", "pr2",  "pr3"};
// Those whose --trace is pinned too (NAME.trace.jsonl; tools/update-golden's list).
const std::vector<std::string> kTraced{"arena", "pr1-cl", "pr1-dp"};

// COURIER_CACHE_DIR set to `folder` while it lives.
class CacheFolder {
 public:
  explicit CacheFolder(const std::filesystem::path& folder) {
    if (const char* old = std::getenv("COURIER_CACHE_DIR")) old_ = old;
    ::setenv("COURIER_CACHE_DIR", folder.c_str(), 1);
  }
  ~CacheFolder() {
    if (old_)
      ::setenv("COURIER_CACHE_DIR", old_->c_str(), 1);
    else
      ::unsetenv("COURIER_CACHE_DIR");
  }
  CacheFolder(const CacheFolder&) = delete;
  CacheFolder& operator=(const CacheFolder&) = delete;

 private:
  std::optional<std::string> old_;
};

// `profile` with its first class profile's first breakpoint 5% higher.
std::string raise_class_breakpoint(const std::string& profile) {
  const std::size_t classes = profile.find("\nprofile_classes:\n");
  REQUIRE(classes != std::string::npos);
  const std::string marker = "        - [";
  const std::size_t at = profile.find(marker, classes);
  REQUIRE(at != std::string::npos);
  const std::size_t comma = profile.find(", ", at);
  const std::size_t end = profile.find("]", comma);
  const double y = std::stod(profile.substr(comma + 2, end - comma - 2));
  return profile.substr(0, comma + 2) + fmt::format("{}", y * 1.05) + profile.substr(end);
}

}  // namespace

TEST_CASE("the regression set is exactly its listed scenarios, each with its pinned output") {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kDir))
    files.insert(entry.path().filename().string());
  std::set<std::string> expected;
  for (const std::string& name : kTraced) expected.insert(name + ".trace.jsonl");
  for (const std::string& name : kScenarios) {
    expected.insert(name + ".yaml");
    expected.insert(name + ".expected.json");
  }
  CHECK(files == expected);
}

TEST_CASE("every regression scenario reproduces its pinned output byte for byte") {
  int checked = 0;
  for (const std::string& name : kScenarios) {
    CAPTURE(name);
    const auto expected = kDir / (name + ".expected.json");
    REQUIRE(std::filesystem::exists(expected));
    CHECK(run({"run", (kDir / (name + ".yaml")).string(), "--json"}) == read_file(expected));
    ++checked;
  }
  CHECK(checked == 10);
}

TEST_CASE(
    "the traced scenarios reproduce their pinned traces, and traces do not depend on the run") {
  const courier::testing::ScratchDir dir("courier_regression_test");
  for (const std::string& name : kTraced) {
    CAPTURE(name);
    const std::string trace = dir.file(name + ".jsonl").string();
    run({"run", (kDir / (name + ".yaml")).string(), "--trace", trace});
    const std::string first = read_file(trace);
    CHECK(first == read_file(kDir / (name + ".trace.jsonl")));
    run({"run", (kDir / (name + ".yaml")).string(), "--trace", trace});
    CHECK(read_file(trace) == first);
  }
}

TEST_CASE(
    "a warm cache from calibration code that computed otherwise cannot change a pinned output") {
  // The masking case: a build whose calibration gave one class breakpoint
  // 5% higher, with kCalibrationVersion left as it was, warmed the cache
  // with a validly checksummed entry for pr1's world. Its canary calibration
  // computed otherwise too, so its key is not ours, and pr1 recalibrates.
  const courier::testing::ScratchDir dir("courier_regression_cache");
  const std::string pr1 = (kDir / "pr1.yaml").string();
  const std::string expected = read_file(kDir / "pr1.expected.json");
  const courier::Scenario s = courier::load_scenario(pr1);
  const courier::CalibrationSetup setup = courier::scenario_calibration_setup(
      s, courier::auto_legs(s.world->width, s.world->height), courier::kAutoTourTrials);
  const courier::FileCache fresh(dir.file("fresh"));
  {
    const CacheFolder use(fresh.folder());
    CHECK(run({"run", pr1, "--json"}) == expected);
  }
  const std::optional<std::string> profile = fresh.get(courier::auto_profile_key(setup));
  REQUIRE(profile);
  const std::string stale = raise_class_breakpoint(*profile);
  // Read, such an entry would change the output: the check below can fail.
  const courier::FileCache forced(dir.file("forced"));
  forced.put(courier::auto_profile_key(setup), stale);
  {
    const CacheFolder use(forced.folder());
    CHECK(run({"run", pr1, "--json"}) != expected);
  }
  // Under the key the other build computed, it is never read.
  const courier::FileCache warm(dir.file("warm"));
  const std::string their_key = courier::auto_profile_key(
      setup, courier::FileCache::hash(raise_class_breakpoint(courier::calibration_canary_text())));
  REQUIRE(their_key != courier::auto_profile_key(setup));
  warm.put(their_key, stale);
  REQUIRE(warm.get(their_key) == stale);
  {
    const CacheFolder use(warm.folder());
    CHECK(run({"run", pr1, "--json"}) == expected);
  }
  CHECK(warm.get(courier::auto_profile_key(setup)) == *profile);
}
