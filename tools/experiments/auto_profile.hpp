// `profile: auto`: the profiles calibrated for a scenario's own kind of world.
//
// Auto applies when a scenario says `profile: auto`, and by default whenever
// a grid scenario names no profile and its world is not the kind the
// built-in profile was measured on (random 64 x 64, density 0.2, the default
// motion model): a map, another size or density, another motion model. The
// calibration is exactly `courier calibrate --scenario FILE` with
// auto_legs(W, H) legs and kAutoTourTrials tours per n (profile_calibration.hpp),
// computed on first use with every core and kept in the cache
// (tools/io/file_cache.hpp), keyed by everything it depends on: the map's
// bytes or the world's size and density, motion, speed, expansion cost,
// deliveries per world, legs, seed, the program's calibration version and
// the calibration digest.
//
// The calibration digest stands for the calibration code itself: a hash of
// every record and of the profile file that a tiny canary calibration gives
// (calibration_canary_setup(): random 12 x 12 worlds, 300 legs, the fewest
// that make classes of d, at 7 budgets in both leg orders, 3 tours each of
// 4 to 6 locations, seed 1), measured and reduced by the very functions
// `courier calibrate` and `profile: auto` use, on one thread. It is
// computed once per process, on the first cache key asked for (a run that
// uses no auto profile never computes it), and takes about 3 ms. When a
// change to the code changes what calibration computes, the canary's bytes
// change with it, and so does every key: a cache warmed by an earlier build
// is not read, no version bump needed. A change the canary cannot see (one
// that only shows on maps, on legs longer than a 12 x 12 world holds, at
// other budgets, with another planner or motion model) still needs
// kCalibrationVersion (auto_profile.cpp) bumped by hand.
#pragma once

#include <string>
#include <string_view>

#include "tools/experiments/profile_calibration.hpp"
#include "tools/io/file_cache.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

inline constexpr int kAutoLegs = 2400;
inline constexpr int kAutoMinLegs = 300;  // three classes of d (calibration.hpp)
inline constexpr int kAutoTourTrials = 100;

// The legs an auto calibration measures on a width x height world: kAutoLegs
// up to 512 x 512, beyond that as many as hold the same total length of leg
// (legs grow with W + H, and A*'s work on a leg faster still), at least
// kAutoMinLegs.
int auto_legs(int width, int height);

// Whether `s` plans with an auto calibration (see above).
bool uses_auto_profile(const Scenario& s);

// The cache key of its calibration, with calibration_digest().
std::string auto_profile_key(const CalibrationSetup& setup);
// The same with another digest: the key a build whose calibration computed
// differently would use.
std::string auto_profile_key(const CalibrationSetup& setup, std::string_view digest);

// The canary calibration (above): its setup, its bytes (records and profile
// file) and their hash, computed once.
CalibrationSetup calibration_canary_setup();
std::string calibration_canary_text();
const std::string& calibration_digest();

// Fills s.profile_file when uses_auto_profile(s): from the cache, or
// calibrated now and cached. For a profile file given explicitly, logs one
// warning when the scenario lies outside what it was measured on (world,
// map, motion, leg lengths). Throws InputError as calibration does.
// `world`: the scenario's world, build_world(s), when the caller has built
// it (opened_scenario.hpp); else it is built here.
void resolve_profile(Scenario& s, const FileCache& cache, const World* world = nullptr);
// The same with FileCache::from_environment().
void resolve_profile(Scenario& s, const World* world = nullptr);

}  // namespace courier
