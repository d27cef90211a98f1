// Performance profiles in YAML: inline in a scenario, or in a profile file
// (what `courier calibrate` writes).
//
//   profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}           # the paper's form
//   profile: {breakpoints: [[0, 2.34], [0.5, 1.96], [17, 1.05]]}  # general convex form
//   profile: {breakpoints: [...], complete_at: 0.94}  # + mean cost of a complete plan
//   profile: {file: profiles/standard.yaml}                      # a profile file
//   profile: auto              # calibrated for this scenario's kind of world, cached
//   tour_profile: {file: profiles/standard.yaml}                 # its tour model
//   tour_profile: {optimal_length: 15.0, lambda: 0.29, exchange_time: 0.2}
//   tour_profile: {optimal_length: 15.0, lambda: [[10, 0.4], [30, 0.2]], exchange_time: 0.2}
//
// A profile file is a mapping with `profile` and optionally `tour_profile`,
// in the forms above, and an optional free-form `calibration` mapping that
// records how it was measured. Relative file names resolve against the file
// that names them. Every problem is an InputError at the offending node.
#pragma once

#include <optional>
#include <string>

#include "scheduling/path_profile.hpp"
#include "scheduling/tour_profile.hpp"
#include "tools/scenario/leg_spread.hpp"
#include "tools/scenario/profile_classes.hpp"
#include "tools/scenario/yaml_reader.hpp"

namespace courier {

scheduling::PathProfile read_path_profile(const YamlReader& node);
scheduling::TourProfile read_tour_profile(const YamlReader& node);

// What a tour model may condition on, known before any improvement.
struct TourKnowledge {
  int width = 0, height = 0;  // the world of the tour (0: the file's own)
  // [n]: the length of the minimum spanning tree of the tour's last n
  // locations (n = 0 .. locations; planners/spanning_tree.hpp); empty: the
  // locations are not known.
  std::vector<double> suffix_trees;
};

struct ProfileFile {
  scheduling::PathProfile profile;
  std::optional<scheduling::TourProfile> tour_profile;
  // From `calibration`, when recorded: the expansion cost and speed the
  // profile's seconds were measured at, so it can be rescaled to others.
  std::optional<double> expansion_cost;
  std::optional<double> speed;
  // From `tour_model`: kappa(n) and lambda(n) tables for n locations, and the
  // world they were measured on (D*(n) = kappa(n) sqrt(n W H)).
  std::vector<std::pair<int, double>> kappa;
  std::vector<scheduling::LambdaPoint> lambda;
  // `spanning_tree_ratio`: D*(n) over the length of the locations' minimum
  // spanning tree, for a tour whose locations are known (empty in files
  // calibrated before it was measured).
  std::vector<std::pair<int, double>> tree_ratio;
  // `spanning_tree_residuals`: per n, the quantiles 0%, 5%, ..., 100% of
  // 2-opt's local optimum over that D*, as calibration measured it (empty in
  // older files).
  std::vector<std::pair<int, std::vector<double>>> tree_residuals;
  // From `calibration.paper_form`: the paper's one-slope fit to the same
  // measurements, kept to compare against.
  std::optional<scheduling::PathProfile> paper_form;
  // `improved_profile`: the same calibration with the legs in 2-opt's
  // improved order, for the legs driven after tour improvement.
  std::optional<scheduling::PathProfile> improved_profile;
  // `profile_classes`, `improved_profile_classes`: the same conditioned on
  // leg length (profile_classes.hpp); absent in older files.
  std::optional<ProfileClasses> classes, improved_classes;
  // `spread`: single legs around the profile, for prediction intervals;
  // `improved_spread`: the same around improved_profile (absent in older files).
  std::optional<LegSpread> spread, improved_spread;
  // From `calibration`: what it was measured on (its domain of validity).
  struct Domain {
    std::optional<int> width, height;
    std::optional<double> density;
    std::string map_hash;  // empty: random worlds
    std::optional<double> min_distance, max_distance;
    std::optional<double> unplanned_speed_factor, wall_following_speed_factor;
  } domain;
  std::string name;  // the file it was read from, for messages

  // The tour profile of its tour model for `locations` locations (start
  // included), lambda(n) and t0 = exchange_cost, with D*(n) for every
  // calibrated n up to `locations` (Pr-III's suffixes): spanning_tree_ratio(n)
  // times the suffix's tree when both are known (conditional: it differs
  // between worlds where 2-opt's result does), else kappa(n) sqrt(n W H).
  // Null when it has no tour model or does not cover n.
  std::optional<scheduling::TourProfile> tour_for(int locations, double exchange_cost,
                                                  const TourKnowledge& known = {}) const;
  // The spread of tour_for's conditional D* for `locations` locations: its
  // residual quantiles; empty when the file has none for that n.
  std::vector<double> tour_residuals(int locations) const;
  // Its path profile (the improved-order one when asked and present)
  // rescaled to another expansion cost and speed: deliberation per cell
  // scales with the cost of an expansion, travel per cell with 1/v.
  scheduling::PathProfile path_profile(double expansion_cost, double speed,
                                       bool improved_order) const;
  // The profile of legs of d cells (its class's), rescaled the same way;
  // null when the file has no classes.
  std::optional<scheduling::PathProfile> class_profile(double d, double expansion_cost,
                                                       double speed, bool improved_order) const;
  // A measured profile rescaled to another expansion cost and speed.
  scheduling::PathProfile rescaled(const scheduling::PathProfile& measured, double expansion_cost,
                                   double speed) const;
};
ProfileFile load_profile_file(const std::string& path);
ProfileFile parse_profile_file(const std::string& text, const std::string& name);

}  // namespace courier
