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
// deliveries per world, legs, seed and the program's calibration version.
#pragma once

#include <string>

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

// The cache key of its calibration.
std::string auto_profile_key(const CalibrationSetup& setup);

// Fills s.profile_file when uses_auto_profile(s): from the cache, or
// calibrated now and cached. For a profile file given explicitly, logs one
// warning when the scenario lies outside what it was measured on (world,
// map, motion, leg lengths). Throws InputError as calibration does.
void resolve_profile(Scenario& s, const FileCache& cache);
// The same with FileCache::from_environment().
void resolve_profile(Scenario& s);

}  // namespace courier
