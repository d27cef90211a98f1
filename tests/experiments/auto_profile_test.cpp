// profile: auto and its cache: keys change when any input changes and not
// otherwise, and with the calibration code's results (the canary's digest);
// a corrupt or truncated entry is rebuilt, never trusted; an auto run equals
// a run with the profile file calibrate --scenario writes.
#include "tools/experiments/auto_profile.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include "../scratch_dir.hpp"
#include "sim/input_error.hpp"
#include "sim/world_generator.hpp"
#include "tools/experiments/batch.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/io/file_cache.hpp"
#include "tools/io/log.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/planning.hpp"
#include "tools/scenario/scenario.hpp"
#include "tools/scenario/scenario_metric.hpp"

namespace {

using namespace courier;
namespace fs = std::filesystem;

using testing::ScratchDir;
using testing::write_file;

Scenario scenario(const std::string& yaml) { return parse_scenario(yaml, "test.yaml"); }

std::string key_of(const std::string& yaml) {
  return auto_profile_key(scenario_calibration_setup(scenario(yaml), kAutoLegs, kAutoTourTrials));
}

const std::string kBase =
    "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\nseed: 3\n";

}  // namespace

TEST_CASE("the cache key changes with every input the calibration depends on, and only then") {
  const std::string base = key_of(kBase);
  // Not an input of the calibration: the scenario's own seed and scheduler.
  CHECK(key_of("world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\nseed: 9\n"
               "scheduler: pr2\n") == base);
  // Inputs: size, density, motion, speed, expansion cost, deliveries per world.
  for (const std::string other : {
           "world: {width: 25, height: 20, obstacle_density: 0.2}\ndeliveries: 5\n",
           "world: {width: 24, height: 21, obstacle_density: 0.2}\ndeliveries: 5\n",
           "world: {width: 24, height: 20, obstacle_density: 0.25}\ndeliveries: 5\n",
           "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\n"
           "motion: {unplanned_speed_factor: 0.2}\n",
           "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\n"
           "robot: {speed: 2}\n",
           "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\n"
           "planning: {expansion_cost: 0.2}\n",
           "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 20\n",
       }) {
    INFO(other);
    CHECK(key_of(other) != base);
  }
  // A map's bytes, not its name.
  const ScratchDir dir("courier_auto_profile_test");
  const std::string map = "type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n";
  for (const char* name : {"a.map", "b.map"}) dir.write(name, map);
  dir.write("c.map", "type octile\nheight 3\nwidth 4\nmap\n....\n..@.\n....\n");
  auto map_key = [&](const char* name) {
    const fs::path file =
        dir.write("s.yaml", std::string("world: {map: ") + name + "}\ndeliveries: 2\n");
    return auto_profile_key(
        scenario_calibration_setup(load_scenario(file.string()), kAutoLegs, kAutoTourTrials));
  };
  CHECK(map_key("a.map") == map_key("b.map"));
  CHECK(map_key("a.map") != map_key("c.map"));
}

TEST_CASE("the cache key covers the landmark metric: whether it is on, and its table's count") {
  const ScratchDir dir("courier_auto_profile_test");
  dir.write("m.map", "type octile\nheight 4\nwidth 6\nmap\n......\n.@@@@.\n......\n......\n");
  auto map_key = [&](const std::string& extra) {
    const fs::path file = dir.write("s.yaml", "world: {map: m.map}\ndeliveries: 2\n" + extra);
    const Scenario s = load_scenario(file.string());
    const CalibrationSetup setup = scenario_calibration_setup(s, kAutoLegs, kAutoTourTrials);
    // The setup measures legs by the bound exactly when the scenario's legs are.
    CHECK(setup.path.landmark_metric == uses_landmark_metric(s));
    return auto_profile_key(setup);
  };
  // A map: on by default, off with landmarks: 0; each count its own key.
  const std::string on = map_key(""), off = map_key("planning: {landmarks: 0}\n");
  const std::string four = map_key("planning: {landmarks: 4}\n"),
                    eight = map_key("planning: {landmarks: 8}\n");
  CHECK(on.find("metric=landmarks") != std::string::npos);
  CHECK(off.find("metric=") == std::string::npos);
  for (const std::string* k : {&off, &four, &eight}) CHECK(*k != on);
  CHECK(four != eight);
  CHECK(four != off);
  CHECK(map_key("planning: {landmarks: 4}\n") == four);
  // The metric, not the planner: alt (a map's default) and astar with the
  // same table differ by their planner.
  CHECK(map_key("planner: astar\nplanning: {landmarks: 4}\n") != four);
  CHECK(map_key("planner: alt\nplanning: {landmarks: 4}\n") == four);
  // A generated world: Manhattan, the key it always had, unless landmarks are given.
  const std::string plain = key_of(kBase);
  CHECK(key_of(kBase + "planning: {landmarks: 0}\n") == plain);
  CHECK(plain.find("metric=") == std::string::npos);
  const std::string given = key_of(kBase + "planning: {landmarks: 6}\n");
  CHECK(given != plain);
  CHECK(given.find("metric=landmarks:6") != std::string::npos);
}

TEST_CASE(
    "auto calibration measures fewer legs only beyond 512 x 512, keeping their total length") {
  CHECK(auto_legs(24, 20) == kAutoLegs);
  CHECK(auto_legs(512, 512) == kAutoLegs);
  CHECK(auto_legs(1024, 1024) == kAutoLegs / 2);
  CHECK(auto_legs(4096, 4096) == kAutoMinLegs);
  CHECK(auto_legs(4096, 16) == kAutoLegs * 1024 / 4112);
  int last = kAutoLegs;
  for (int side = 2; side <= 4096; side += 37) {
    const int legs = auto_legs(side, side);
    CHECK(legs <= last);
    CHECK(legs >= kAutoMinLegs);
    last = legs;
  }
}

TEST_CASE("tour trials draw from the largest component of the map, or of one random world") {
  const ScratchDir dir("courier_auto_profile_test");
  // Two rooms: the left one (3 x 3) is the larger.
  dir.write("two.map", "type octile\nheight 3\nwidth 6\nmap\n...@..\n...@..\n...@@@\n");
  dir.write("s.yaml", "world: {map: two.map}\ndeliveries: 3\n");
  CalibrationSetup setup =
      scenario_calibration_setup(load_scenario(dir.file("s.yaml").string()), 40, 3);
  const std::vector<Cell> cells = tour_cells(setup.tour);
  REQUIRE(cells.size() == 9);
  for (const Cell c : cells) CHECK(c.x < 3);
  // Filled once or computed per unit: the same records.
  TourCalibrationOptions filled = setup.tour;
  filled.cells = std::make_shared<const std::vector<Cell>>(cells);
  for (std::size_t u = 0; u < tour_units(setup.tour); ++u)
    CHECK(measure_tour_unit(setup.tour, u) == measure_tour_unit(filled, u));
  // Random worlds: the free cells of one world drawn from the seed.
  TourCalibrationOptions random;
  random.width = 30, random.height = 20, random.density = 0.3, random.seed = 4;
  const Grid g = random_grid(30, 20, 0.3, 4 * 7919);
  CHECK(tour_cells(random) == largest_component(g));
  // Too few cells for the tour: a clear error, not a hang.
  TourCalibrationOptions small = setup.tour;
  small.min_locations = small.max_locations = 10;
  CHECK_THROWS_WITH_AS(measure_tour_unit(small, 0),
                       doctest::Contains("9 free cells in its largest component, need 10"),
                       InputError);
}

TEST_CASE("a cache entry is returned only whole and for its own key") {
  const ScratchDir dir("courier_auto_profile_test");
  const FileCache cache(dir.file("cache"));
  CHECK_FALSE(cache.get("k1"));
  cache.put("k1", "content one\n");
  REQUIRE(cache.get("k1"));
  CHECK(*cache.get("k1") == "content one\n");
  CHECK_FALSE(cache.get("k2"));
  const fs::path entry = cache.entry_path("k1");
  const std::string whole = read_text_file(entry.string(), "entry", 1 << 20);
  SUBCASE("truncated") {
    write_file(entry, whole.substr(0, whole.size() - 3));
    CHECK_FALSE(cache.get("k1"));
  }
  SUBCASE("corrupted content") {
    std::string bad = whole;
    bad[bad.size() - 3] = 'X';
    write_file(entry, bad);
    CHECK_FALSE(cache.get("k1"));
  }
  SUBCASE("another key's entry under this name") {
    fs::copy_file(entry, cache.entry_path("k2"));
    CHECK_FALSE(cache.get("k2"));
  }
  SUBCASE("garbage") {
    write_file(entry, "not a cache entry");
    CHECK_FALSE(cache.get("k1"));
  }
}

TEST_CASE("profile: auto calibrates once, caches, rebuilds a corrupt entry, and equals calibrate") {
  const ScratchDir dir("courier_auto_profile_test");
  const FileCache cache(dir.file("cache"));
  Scenario s = scenario(kBase);
  CHECK(uses_auto_profile(s));  // 24 x 20 is not the built-in profile's world
  // First use says so, in one line at the default level; a cached use is silent.
  std::ostringstream log;
  configure_log(LogLevel::warn, log);
  resolve_profile(s, cache);
  REQUIRE(s.profile_file);
  const std::string note = log.str();
  CHECK(note.rfind("courier: note: test.yaml: calibrating profiles", 0) == 0);
  CHECK(std::count(note.begin(), note.end(), '\n') == 1);
  log.str("");
  Scenario cached = scenario(kBase);
  resolve_profile(cached, cache);
  CHECK(log.str().empty());
  reset_log();
  const CalibrationSetup setup = scenario_calibration_setup(s, kAutoLegs, kAutoTourTrials);
  const fs::path entry = cache.entry_path(auto_profile_key(setup));
  REQUIRE(fs::exists(entry));
  const auto first = s.profile_file->profile.breakpoints();
  REQUIRE(s.profile_file->spread);
  // The same bytes as calibrating directly.
  std::vector<std::string> records;
  for (std::size_t u = 0; u < calibration_units(setup); ++u)
    records.push_back(measure_calibration_unit(setup, u));
  const std::string direct = profile_file_text(setup, reduce_calibration(setup, records));
  CHECK(*cache.get(auto_profile_key(setup)) == direct);
  // A truncated entry is rebuilt to the same bytes.
  const std::string whole = read_text_file(entry.string(), "entry", 1 << 24);
  write_file(entry, whole.substr(0, whole.size() / 2));
  Scenario again = scenario(kBase);
  resolve_profile(again, cache);
  CHECK(read_text_file(entry.string(), "entry", 1 << 24) == whole);
  CHECK(again.profile_file->profile.breakpoints().size() == first.size());
  // The standard world keeps the built-in profile.
  Scenario standard = scenario("world: {width: 64, height: 64}\ndeliveries: 12\n");
  CHECK_FALSE(uses_auto_profile(standard));
  resolve_profile(standard, cache);
  CHECK_FALSE(standard.profile_file);
}

TEST_CASE("the key holds the calibration digest: the hash of a canary calibration like any other") {
  const CalibrationSetup setup =
      scenario_calibration_setup(scenario(kBase), kAutoLegs, kAutoTourTrials);
  const std::string canary = calibration_canary_text();
  CHECK(calibration_digest() == FileCache::hash(canary));
  CHECK(calibration_canary_text() == canary);
  CHECK(auto_profile_key(setup) == auto_profile_key(setup, calibration_digest()));
  CHECK(auto_profile_key(setup, FileCache::hash(canary + " ")) != auto_profile_key(setup));
  CHECK(auto_profile_key(setup).find(calibration_digest()) != std::string::npos);
  // The canary is a calibration as `profile: auto` and `courier calibrate`
  // run it (a batch on several threads), records and profile file, byte
  // for byte: what changes calibration's results changes the digest.
  const CalibrationSetup c = calibration_canary_setup();
  REQUIRE(c.tour.seed == c.path.seed);
  BatchOptions batch;
  batch.threads = 3;
  batch.fingerprint = calibration_fingerprint(c);
  const std::vector<std::string> records = run_batch(
      calibration_units(c), [&c](std::size_t u) { return measure_calibration_unit(c, u); }, batch);
  std::string expected = calibration_fingerprint(c) + "\n";
  for (const std::string& r : records) expected += r + "\n";
  const std::string written = profile_file_text(c, reduce_calibration(c, records));
  CHECK(canary == expected + written);
  // Its class profiles are there too (the masking case changed a class's).
  CHECK(written.find("\nprofile_classes:\n") != std::string::npos);
}

TEST_CASE("a scenario's tour calibration covers its locations, up to kMaxScenarioTourLocations") {
  auto max_locations = [](int deliveries) {
    const Scenario s = scenario("world: {width: 24, height: 20, obstacle_density: 0.2}\n" +
                                fmt::format("deliveries: {}\n", deliveries));
    return scenario_calibration_setup(s, kAutoLegs, kAutoTourTrials).tour.max_locations;
  };
  CHECK(max_locations(2) == 4);    // the fewest the tour model has
  CHECK(max_locations(12) == 13);  // as before
  CHECK(max_locations(29) == 30);
  CHECK(max_locations(40) == 41);  // was 30: pr2 on 40 deliveries failed after calibrating
  CHECK(max_locations(200) == kMaxScenarioTourLocations);
}

TEST_CASE("a tour longer than profile: auto's model says so without naming its cache entry") {
  const ScratchDir dir("courier_auto_profile_test");
  const FileCache cache(dir.file("cache"));
  // A tiny calibration stands in for auto's: its tour model covers 4..6.
  Scenario s = scenario(
      "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 9\n"
      "scheduler: pr2\n");
  CalibrationSetup setup = calibration_canary_setup();
  setup.tour.cells = std::make_shared<const std::vector<Cell>>(tour_cells(setup.tour));
  std::vector<std::string> records;
  for (std::size_t u = 0; u < calibration_units(setup); ++u)
    records.push_back(measure_calibration_unit(setup, u));
  const fs::path entry = dir.file("0123456789abcdef0123456789abcdef.yaml");
  s.profile_file = std::make_shared<const ProfileFile>(parse_profile_file(
      profile_file_text(setup, reduce_calibration(setup, records)), entry.string()));
  s.auto_profile = true;
  try {
    plan_scenario(ResolvedScenario(s));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(e.kind() == InputError::Kind::uncalibrated);
    CHECK(m.find("0123456789abcdef") == std::string::npos);
    CHECK(m.find("covers 4..6 locations, not 10") != std::string::npos);
    CHECK(m.find("--max-locations 10") != std::string::npos);
  }
}
