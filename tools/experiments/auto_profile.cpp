#include "tools/experiments/auto_profile.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "tools/experiments/batch.hpp"
#include "tools/io/log.hpp"
#include "tools/scenario/default_profile.hpp"

namespace courier {
namespace {

// Bumped whenever calibration computes something different for the same
// inputs where the canary (auto_profile.hpp) cannot see it.
constexpr const char* kCalibrationVersion = "courier calibration 8";

// One warning per mismatch between a profile file's domain and the scenario.
void warn_outside_domain(const Scenario& s) {
  const ProfileFile& f = *s.profile_file;
  const ProfileFile::Domain& d = f.domain;
  const WorldSpec& w = *s.world;
  std::string why;
  if (!d.map_hash.empty() && w.map_file.empty())
    why = "it was measured on a map, the scenario has a random world";
  else if (d.map_hash.empty() && !w.map_file.empty())
    why = "it was measured on random worlds, the scenario uses the map " + w.map_file;
  else if (w.map_file.empty() &&
           ((d.width && *d.width != w.width) || (d.height && *d.height != w.height)))
    why = fmt::format("it was measured on {} x {} worlds, the scenario's is {} x {}",
                      d.width.value_or(0), d.height.value_or(0), w.width, w.height);
  else if (w.map_file.empty() && d.density && *d.density != w.obstacle_density)
    why = fmt::format("it was measured at obstacle density {}, the scenario's is {}", *d.density,
                      w.obstacle_density);
  else if ((d.unplanned_speed_factor &&
            *d.unplanned_speed_factor != s.motion.unplanned_speed_factor) ||
           (d.wall_following_speed_factor &&
            *d.wall_following_speed_factor != s.motion.wall_following_speed_factor))
    why = "it was measured with another motion model";
  if (!why.empty())
    log_warn("{}: profile {} used outside what it was measured on: {}", s.file, f.name, why);
}

}  // namespace

int auto_legs(int width, int height) {
  const long side = static_cast<long>(width) + height;
  return static_cast<int>(std::clamp(kAutoLegs * 1024L / std::max(side, 1L),
                                     static_cast<long>(kAutoMinLegs),
                                     static_cast<long>(kAutoLegs)));
}

bool uses_auto_profile(const Scenario& s) {
  if (s.auto_profile) return true;
  return !s.abstract() && !s.profile && !s.profile_file && !measured_by_default_profile(s);
}

CalibrationSetup calibration_canary_setup() {
  CalibrationSetup setup;
  setup.path.width = 12;
  setup.path.height = 12;
  setup.path.density = 0.2;
  setup.path.legs = 300;  // the fewest with three classes of d (calibration.cpp)
  setup.path.locations_per_world = 25;
  setup.path.expansions_per_cell = {0, 0.5, 1, 2, 4, 8, 64};
  setup.tour.trials = 3;
  setup.tour.min_locations = 4;
  setup.tour.max_locations = 6;
  link_tour_options(setup);
  return setup;
}

std::string calibration_canary_text() {
  const CalibrationSetup setup = calibration_canary_setup();
  std::string text = calibration_fingerprint(setup) + "\n";
  std::vector<std::string> records;
  for (std::size_t u = 0; u < calibration_units(setup); ++u) {
    records.push_back(measure_calibration_unit(setup, u));
    text += records.back() + "\n";
  }
  return text + profile_file_text(setup, reduce_calibration(setup, records));
}

const std::string& calibration_digest() {
  static const std::string digest = FileCache::hash(calibration_canary_text());
  return digest;
}

std::string auto_profile_key(const CalibrationSetup& setup) {
  return auto_profile_key(setup, calibration_digest());
}

std::string auto_profile_key(const CalibrationSetup& setup, std::string_view digest) {
  return fmt::format("{}\n{}\nexpansion_cost={}\ncalibration_digest={}", kCalibrationVersion,
                     calibration_fingerprint(setup), setup.expansion_cost, digest);
}

void resolve_profile(Scenario& s, const FileCache& cache, const World* world) {
  if (s.profile_file && !s.auto_profile) {
    if (!s.abstract()) warn_outside_domain(s);
    return;
  }
  if (!uses_auto_profile(s) || s.profile_file) return;
  if (s.abstract())
    throw InputError(s.file, 0, 0,
                     "`profile: auto` needs a grid scenario (a world to calibrate on)");
  // The scenario's own world first: its errors (blocked or unreachable
  // cells, too few free cells) are the scenario's, not the calibration's.
  std::optional<World> built;
  if (world == nullptr) world = &built.emplace(build_world(s));
  const Grid& grid = world->grid;
  CalibrationSetup setup =
      scenario_calibration_setup(s, auto_legs(grid.width(), grid.height()), kAutoTourTrials, &grid);
  const std::string key = auto_profile_key(setup);
  std::optional<std::string> text = cache.get(key);
  // An entry that does not parse (written by another version) is rebuilt;
  // one that does is used as parsed (parsing is most of a cached run).
  std::optional<ProfileFile> cached;
  if (text) {
    try {
      cached = parse_profile_file(*text, cache.entry_path(key).string());
    } catch (const InputError&) {
      text.reset();
    }
  }
  if (!text) {
    // First use of this kind of world: minutes on a large map, so say so
    // (one line; a progress bar too when stderr is a terminal).
    log_note(
        fmt::format("{}: calibrating profiles for this kind of world, once ({} legs; "
                    "cached in {} for later runs)",
                    s.file, setup.path.legs, cache.folder().string()));
    setup.tour.cells = std::make_shared<const std::vector<Cell>>(tour_cells(setup.tour));
    BatchOptions batch;
    batch.fingerprint = calibration_fingerprint(setup);
    if (log_enabled(LogLevel::warn) && ::isatty(STDERR_FILENO) != 0) {
      batch.progress = &std::cerr;
      batch.unit_name = "calibration units";
    }
    const std::vector<std::string> records = run_batch(
        calibration_units(setup),
        [&setup](std::size_t u) { return measure_calibration_unit(setup, u); }, batch);
    try {
      text = profile_file_text(setup, reduce_calibration(setup, records));
    } catch (const std::invalid_argument& e) {
      throw InputError(s.file, 0, 0,
                       std::string("the profile calibrated for this world, robot speed and "
                                   "planning costs is not valid (") +
                           e.what() + "): check the scenario's magnitudes",
                       InputError::Kind::value);
    }
    cache.put(key, *text);
  }
  s.profile_file = std::make_shared<const ProfileFile>(
      cached ? std::move(*cached) : parse_profile_file(*text, cache.entry_path(key).string()));
  s.auto_profile = true;
}

void resolve_profile(Scenario& s, const World* world) {
  resolve_profile(s, FileCache::from_environment(), world);
}

}  // namespace courier
