// Batches (tools/experiments/batch.hpp) and estimates
// (tools/experiments/estimate.hpp): results in index order whatever the
// thread count, shards that merge into exactly the single run, journals that
// resume without redoing or losing a unit, and confidence intervals against
// hand computation.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ios>
#include <map>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"
#include "tools/experiments/batch.hpp"
#include "tools/experiments/estimate.hpp"

using namespace courier;

namespace {

using courier::testing::read_file;

// A unit whose record depends on its index only (and takes uneven time).
std::string unit(std::size_t i) {
  Rng rng(i);
  double sum = 0;
  for (std::uint64_t k = 0, n = rng.below(20000); k < n; ++k) sum += rng.uniform();
  return std::to_string(i) + " " + std::to_string(sum);
}

std::filesystem::path scratch(const std::string& name) {
  static const courier::testing::ScratchDir dir("courier_batch_test");
  return dir.file(name);
}

}  // namespace

TEST_CASE("records come back in index order, the same for 1, 2 and 7 threads") {
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < 157; ++i) expected.push_back(unit(i));
  for (unsigned threads : {1u, 2u, 7u}) {
    BatchOptions o;
    o.threads = threads;
    o.fingerprint = "test";
    CHECK(run_batch(157, unit, o) == expected);
  }
}

TEST_CASE("shard ranges partition the units, contiguous and balanced") {
  for (std::size_t count : {0u, 1u, 7u, 100u, 101u})
    for (std::size_t n : {1u, 2u, 3u, 8u, 200u}) {
      std::size_t next = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const UnitRange r = shard_range(count, {i, n});
        CHECK(r.first == next);
        CHECK(r.last - r.first <= count / n + 1);
        next = r.last;
      }
      CHECK(next == count);
    }
}

TEST_CASE("N shard files merge into exactly the records of one run") {
  const std::size_t count = 53;
  BatchOptions whole;
  whole.fingerprint = "job A";
  const std::vector<std::string> single = run_batch(count, unit, whole);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < 4; ++i) {
    BatchOptions o;
    o.fingerprint = "job A";
    o.shard = {i, 4};
    const auto records = run_batch(count, unit, o);
    const auto path = scratch("shard" + std::to_string(i));
    courier::testing::write_file(path, shard_file_text("job A", count, o.shard, records));
    files.push_back(path.string());
  }
  // Any order of the files.
  CHECK(merge_shards({files[2], files[0], files[3], files[1]}, "job A", count) == single);
  // A missing shard, a repeated shard, another job: errors naming the file.
  CHECK_THROWS_AS(merge_shards({files[0], files[1], files[2]}, "job A", count), InputError);
  CHECK_THROWS_AS(merge_shards({files[0], files[0], files[1], files[2], files[3]}, "job A", count),
                  InputError);
  CHECK_THROWS_WITH_AS(merge_shards(files, "job B", count),
                       doctest::Contains("written by another job"), InputError);
  CHECK_THROWS_AS(merge_shards(files, "job A", count + 1), InputError);
  // A truncated shard file is refused, not read as whole.
  std::string text = read_file(files[1]);
  courier::testing::write_file(files[1], text.substr(0, text.size() - 3));
  CHECK_THROWS_WITH_AS(merge_shards(files, "job A", count), doctest::Contains("truncated"),
                       InputError);
  for (const auto& f : files) std::filesystem::remove(f);
}

TEST_CASE("an interrupted run resumes from its journal: nothing redone, nothing lost") {
  const std::size_t count = 40;
  const auto journal = scratch("journal");
  std::filesystem::remove(journal);
  BatchOptions o;
  o.fingerprint = "resumable";
  o.journal = journal.string();
  o.threads = 2;
  // The first run fails at unit 25: the units finished before are journaled.
  std::atomic<int> calls{0};
  auto failing = [&](std::size_t i) {
    ++calls;
    if (i == 25) throw std::runtime_error("interrupted");
    return unit(i);
  };
  CHECK_THROWS_AS(run_batch(count, failing, o), std::runtime_error);
  const int first_calls = calls;
  // An unfinished last line, as a kill mid-write leaves it, is dropped.
  courier::testing::append_file(journal, "39\tpartial reco");
  calls = 0;
  std::vector<std::size_t> redone;
  auto counting = [&](std::size_t i) {
    ++calls;
    redone.push_back(i);  // threads = 1 below: no race
    return unit(i);
  };
  o.threads = 1;
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < count; ++i) expected.push_back(unit(i));
  CHECK(run_batch(count, counting, o) == expected);
  // Every unit ran exactly once over the two runs, except those in flight
  // when the first run stopped (at most one per thread, plus the failed one).
  CHECK(calls + first_calls <= static_cast<int>(count) + 2);
  CHECK(std::find(redone.begin(), redone.end(), 25) != redone.end());
  // A journal of another job is refused.
  o.fingerprint = "another";
  CHECK_THROWS_WITH_AS(run_batch(count, unit, o), doctest::Contains("written by another job"),
                       InputError);
  remove_journal(o.journal);
  CHECK_FALSE(std::filesystem::exists(journal));
}

TEST_CASE("a unit's exception stops the batch and reaches the caller") {
  BatchOptions o;
  o.threads = 3;
  auto bad = [](std::size_t i) -> std::string {
    if (i == 5) throw InputError("f.yaml", 3, 1, "bad");
    return "x";
  };
  CHECK_THROWS_WITH_AS(run_batch(100, bad, o), "f.yaml:3:1: bad", InputError);
}

namespace {

// The records of a journal or shard file after its 4 header lines, by index;
// every line must be complete and well formed.
std::map<std::size_t, std::string> journaled(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  std::map<std::size_t, std::string> records;
  std::istringstream lines(text);
  std::string line;
  for (int header = 0; header < 4; ++header) REQUIRE(std::getline(lines, line));
  while (std::getline(lines, line)) {
    const std::size_t tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const std::size_t index = std::stoull(line.substr(0, tab));
    CHECK(records.count(index) == 0);
    records[index] = line.substr(tab + 1);
  }
  return records;
}

// A stream whose every write fails, and throws.
struct FailingBuffer : std::streambuf {
  int overflow(int) override { return traits_type::eof(); }
};

}  // namespace

TEST_CASE(
    "a unit that throws at k: one exception, a journal of the records before k, a rerun "
    "that resumes to the uninterrupted result") {
  const std::size_t count = 30, k = 17;
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < count; ++i) expected.push_back(unit(i));
  for (unsigned threads : {1u, 3u}) {
    CAPTURE(threads);
    const auto journal = scratch("throws_at_k");
    std::filesystem::remove(journal);
    BatchOptions o;
    o.fingerprint = "throws at k";
    o.journal = journal.string();
    o.threads = threads;
    auto failing = [&](std::size_t i) {
      if (i == k) throw std::runtime_error("unit 17 failed");
      return unit(i);
    };
    CHECK_THROWS_WITH_AS(run_batch(count, failing, o), "unit 17 failed", std::runtime_error);
    // Units are taken in index order and those in flight finish: every unit
    // before k is journaled, k is not, and every record is the unit's own.
    const std::map<std::size_t, std::string> kept = journaled(journal);
    for (std::size_t i = 0; i < k; ++i) CHECK(kept.count(i) == 1);
    CHECK(kept.count(k) == 0);
    if (threads == 1) CHECK(kept.size() == k);
    for (const auto& [index, record] : kept) CHECK(record == unit(index));
    // The rerun computes exactly the rest and gives the uninterrupted records.
    std::vector<std::size_t> redone;
    std::mutex mutex;
    auto working = [&](std::size_t i) {
      const std::lock_guard lock(mutex);
      redone.push_back(i);
      return unit(i);
    };
    CHECK(run_batch(count, working, o) == expected);
    std::sort(redone.begin(), redone.end());
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < count; ++i)
      if (kept.count(i) == 0) rest.push_back(i);
    CHECK(redone == rest);
    CHECK(journaled(journal).size() == count);
    remove_journal(o.journal);
  }
}

TEST_CASE("a unit that throws a non-std::exception fails as a std::runtime_error naming it") {
  BatchOptions o;
  o.threads = 2;
  o.unit_name = "trials";
  auto odd = [](std::size_t i) -> std::string {
    if (i == 3) throw 42;
    return "x";
  };
  CHECK_THROWS_WITH_AS(run_batch(10, odd, o), doctest::Contains("trials 3"), std::runtime_error);
}

TEST_CASE("an exception in the caller's thread joins the workers and leaves a resumable journal") {
  const std::size_t count = 20;
  const auto journal = scratch("caller_throws");
  std::filesystem::remove(journal);
  FailingBuffer buffer;
  std::ostream progress(&buffer);
  progress.exceptions(std::ios::badbit | std::ios::failbit);
  BatchOptions o;
  o.fingerprint = "caller throws";
  o.journal = journal.string();
  o.threads = 3;
  o.progress = &progress;  // the first redraw throws
  CHECK_THROWS_AS(run_batch(count, unit, o), std::ios_base::failure);
  const std::map<std::size_t, std::string> kept = journaled(journal);
  CHECK(!kept.empty());
  for (const auto& [index, record] : kept) CHECK(record == unit(index));
  o.progress = nullptr;
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < count; ++i) expected.push_back(unit(i));
  CHECK(run_batch(count, unit, o) == expected);
  remove_journal(o.journal);
}

TEST_CASE("a fingerprint splits back into its fields, and a mismatch names those that differ") {
  const std::vector<ScenarioInput> inputs{{"scenario", "my runs/a=b.yaml", "0a"},
                                          {"map", "maps/100%.map", "0b"}};
  const std::string written =
      "job v1 " + fingerprint_field("trials", "10") + input_fields(inputs) + " courier=1";
  CHECK(written ==
        "job v1 trials=10 scenario:my%20runs/a%3Db.yaml=0a map:maps/100%25.map=0b "
        "courier=1");
  CHECK(fingerprint_field("line", "a\nb\tc") == "line=a%0Ab%09c");
  // Another map, another trial count, the scenario gone.
  const std::string current = "job v1 " + fingerprint_field("trials", "20") +
                              input_fields({{"map", "maps/100%.map", "0c"}}) + " courier=1";
  CHECK(fingerprint_difference(written, current) ==
        "trials 10 in the file, 20 now; the map file maps/100%.map has changed; the scenario "
        "file my runs/a=b.yaml was an input in the file, not now");
  CHECK(fingerprint_difference(current, written) ==
        "trials 20 in the file, 10 now; the scenario file my runs/a=b.yaml is an input now, not "
        "in the file; the map file maps/100%.map has changed");
  CHECK(fingerprint_difference("job v1 trials=10 courier=0", "job v1 trials=10 courier=1") ==
        "courier 0 in the file, 1 now");
  // An older format, or one that names no inputs or version.
  CHECK(fingerprint_difference("job v0 trials=10", written) ==
        "its job is `job v0`, this one `job v1` (another command, or an older format)");
  CHECK(fingerprint_difference("job v1 trials=10", written).find("older courier") !=
        std::string::npos);
}

TEST_CASE("--shard accepts i/N with 1 <= i <= N only") {
  CHECK(parse_shard("1/1").index == 0);
  CHECK(parse_shard("3/8").index == 2);
  CHECK(parse_shard("3/8").count == 8);
  for (const char* bad : {"0/4", "5/4", "4", "/4", "1/", "a/b", "-1/4", "1/-4", "1/0", "2/4x"})
    CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
}

TEST_CASE("the ratio of means and its interval match hand computation") {
  // Units (y, x): R = 12 / 6 = 2; residuals y - 2x = 1, -1, 0.
  const std::vector<double> y{3, 3, 6}, x{1, 2, 3};
  const Estimate r = ratio_of_means(y, x);
  CHECK(r.value == doctest::Approx(2.0));
  // se^2 = sum r^2 / (U (U - 1) xbar^2) = 2 / (3 * 2 * 4)
  CHECK(r.half_width == doctest::Approx(1.959963984540054 * std::sqrt(2.0 / 24.0)));
  // A mean of ratios would be (3 + 1.5 + 2) / 3 = 2.1667: not what we compute.
  CHECK(r.value != doctest::Approx(6.5 / 3));
  const std::vector<double> v{1, 2, 3, 4};
  const Estimate m = mean_of(v);
  CHECK(m.value == doctest::Approx(2.5));
  CHECK(standard_deviation(v) == doctest::Approx(std::sqrt(5.0 / 3.0)));
  CHECK(m.half_width == doctest::Approx(1.959963984540054 * std::sqrt(5.0 / 3.0) / 2));
}

TEST_CASE("the interval covers the true ratio about 95% of the time") {
  // 400 experiments of 200 units with known ratio 1.5.
  Rng rng(7);
  int covered = 0;
  for (int e = 0; e < 400; ++e) {
    std::vector<double> y, x;
    for (int u = 0; u < 200; ++u) {
      const double xi = 1 + 10 * rng.uniform();
      x.push_back(xi);
      y.push_back(1.5 * xi + (rng.uniform() - 0.5) * 4);
    }
    const Estimate r = ratio_of_means(y, x);
    covered += std::abs(r.value - 1.5) <= r.half_width;
  }
  CHECK(covered >= 360);  // 95% of 400 = 380; binomial sd 4.4
  CHECK(covered <= 395);
}
