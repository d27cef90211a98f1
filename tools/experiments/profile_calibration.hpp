// A whole calibration as one job: the path profile in both leg orders and the
// tour model, measured on one kind of world, and the profile file it gives.
// Shared by `courier calibrate` (standard worlds or --scenario FILE) and by
// `profile: auto` (tools/experiments/auto_profile.hpp), so the two are the
// same computation and the same bytes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "tools/experiments/calibration.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct CalibrationSetup {
  PathCalibrationOptions path;
  TourCalibrationOptions tour;
  double expansion_cost = 0.3;
  // What the worlds are, for the profile file's domain: "random" or the map's
  // file name and content hash.
  std::string map_name;
  std::string map_hash;
};

// The most locations (start included) a scenario's tour calibration
// covers: tours of more need a tour_profile, or `courier calibrate --scenario
// F --max-locations N` (limits: a 1,000-delivery world calibrates no
// 1,001-location tours on first use).
inline constexpr int kMaxScenarioTourLocations = 60;

// The setup for a scenario's kind of world: its map (locations drawn afresh
// per world) or random worlds of its size and density; its motion model,
// speed, expansion cost and number of deliveries per world; the tour model
// for 4 up to its locations (start included; at most
// kMaxScenarioTourLocations). `legs` and `tour_trials` as
// in `courier calibrate`. `map`: the scenario's map when the caller has read
// it already (its world's grid), so that it is not parsed again. Throws
// InputError for an abstract scenario.
CalibrationSetup scenario_calibration_setup(const Scenario& s, int legs, int tour_trials,
                                            const Grid* map = nullptr);

// Fills in the tour options from the path options (same worlds and seed).
void link_tour_options(CalibrationSetup& setup);

// The job's identity (everything the records depend on), one line; the
// `profile: auto` cache key. Calibrate's journals and shards add a digest of
// the --scenario's files and the program's version (job_fingerprint,
// tools/cli/batch_flags.hpp).
std::string calibration_fingerprint(const CalibrationSetup& setup);

// Units: the path worlds in the random order, the same worlds in 2-opt's
// improved order, then the tours.
std::size_t calibration_units(const CalibrationSetup& setup);
std::string measure_calibration_unit(const CalibrationSetup& setup, std::size_t unit);

struct CalibrationResult {
  PathCalibration path;      // random order
  PathCalibration improved;  // 2-opt's improved order
  std::vector<TourCalibrationRow> tour;
  scheduling::PathProfile convex;
  scheduling::PathProfile improved_convex;
  scheduling::PathProfile paper;
  ProfileClasses classes;           // conditioned on leg length, random order
  ProfileClasses improved_classes;  // ... improved order
};
CalibrationResult reduce_calibration(const CalibrationSetup& setup,
                                     const std::vector<std::string>& records);

// The profile file (tools/scenario/profile_yaml.hpp): both profiles, the tour
// model, the spread of single legs, and the domain it was measured on.
std::string profile_file_text(const CalibrationSetup& setup, const CalibrationResult& result);

}  // namespace courier
