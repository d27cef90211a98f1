// The regression set: each scenarios/regression/*.yaml run gives exactly its
// pinned output (and the arena scenario its pinned trace), byte for byte.
// A difference means behaviour changed: if deliberately, regenerate with
// tools/update-golden and say why in the commit.
#include <doctest/doctest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "tools/cli/app.hpp"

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

}  // namespace

TEST_CASE("every regression scenario reproduces its pinned output byte for byte") {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const auto expected = std::filesystem::path(entry.path()).replace_extension(".expected.json");
    CAPTURE(entry.path().string());
    REQUIRE(std::filesystem::exists(expected));
    CHECK(run({"run", entry.path().string(), "--json"}) == read_file(expected));
    ++checked;
  }
  CHECK(checked >= 8);
}

TEST_CASE("the arena scenario reproduces its pinned trace, and traces do not depend on the run") {
  const auto trace = std::filesystem::temp_directory_path() /
                     ("courier_regression_" + std::to_string(::getpid()) + ".jsonl");
  run({"run", (kDir / "arena.yaml").string(), "--trace", trace.string()});
  const std::string first = read_file(trace);
  CHECK(first == read_file(kDir / "arena.trace.jsonl"));
  run({"run", (kDir / "arena.yaml").string(), "--trace", trace.string()});
  CHECK(read_file(trace) == first);
  std::filesystem::remove(trace);
}
