// A scenario: the YAML file users write (schema in scenarios/README.md).
//
// Two kinds share one schema. A grid scenario has a `world` (random standard
// world or a Moving AI map), a robot and deliveries, and is simulated by
// `courier run`. An abstract scenario has `legs` instead (distances only, no
// grid) and is accepted by `courier plan`, which needs schedulers alone.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/tour_profile.hpp"
#include "sim/grid.hpp"
#include "sim/motion_model.hpp"
#include "sim/world.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace courier {

struct WorldSpec {
  int width = 64;
  int height = 64;
  double obstacle_density = 0.2;
  std::string map_file;  // a Moving AI .map (resolved against the scenario's folder); empty: random
  int map_line = 0;      // where `map` was written in the scenario, for messages
  int map_column = 0;
};

// The planner of a world read from a map when the scenario names none: A*
// with landmark distances (docs/model.md, "Defaults on maps").
inline constexpr const char* kMapDefaultPlanner = "alt";

struct Scenario {
  std::string file;  // where it came from, for messages
  std::string name;
  std::uint64_t seed = 1;

  // Grid scenarios.
  std::optional<WorldSpec> world;
  // A cell as written in the file, with where it was written (for messages).
  struct PlacedCell {
    Cell cell;
    int line = 0;
    int column = 0;
  };
  std::optional<PlacedCell> start;         // absent: drawn from the free cells
  double speed = 1.0;                      // cells per simulated second
  std::vector<PlacedCell> delivery_cells;  // given cells, or ...
  int delivery_count = 0;                  // ... this many drawn at random
  int deliveries_line = 0;                 // where `deliveries` was written, for messages

  // Abstract scenarios: leg distances d_1..d_k.
  std::vector<double> legs;

  std::string scheduler = "pr1";
  // The anytime path planner of every leg (sim/path_planner.hpp): "astar",
  // or one registered with register_path_planner. Absent from the file:
  // astar on a generated world, kMapDefaultPlanner on a map.
  std::string planner = "astar";
  // `planning.landmarks`: the landmarks of the world's table (sim/landmarks.hpp),
  // read by the legs' metric (scenario_metric.hpp: on by default on maps)
  // and by planners that use one (alt). Absent: the default (16, fewer
  // where the table would pass 64 MiB); 0: none, Manhattan legs.
  std::optional<int> landmarks;
  // `tour.distance`: what 2-opt and the tour model measure a tour in
  // (tour_distance.hpp); absent: the default tour_distance_of decides.
  std::optional<TourDistance> tour_distance;

  // Planning costs in simulated seconds per unit of work.
  // Defaults put standard worlds where planning pays: the calibrated
  // profile's first slope c is about 3.5 (paper-form mean slope about 2).
  double expansion_cost = 0.3;  // one A* expansion
  double exchange_cost = 0.05;  // one 2-opt exchange (the tour profile's t0)
  bool carry_over = false;      // unused deliberation enlarges the next leg's allotment
  double monitoring_cost = 0;   // processor seconds per monitoring point (pr1-dp, pr1-voc)
  MotionModel motion;           // unplanned travel (sim/motion_model.hpp)

  // Absent: the calibrated default (grid scenarios) or an error (abstract).
  std::optional<scheduling::PathProfile> profile;
  std::optional<scheduling::TourProfile> tour_profile;
  // `profile: auto`: calibrated for this scenario's kind of world; resolved
  // into profile_file before planning (tools/experiments/auto_profile.hpp).
  bool auto_profile = false;
  // The profile file behind `profile` (`profile: {file: F}` or auto): both
  // leg orders, the tour model, the spread of legs, its domain.
  std::shared_ptr<const ProfileFile> profile_file;
  // `tour_profile: {file: F}`: the tour model of a profile file.
  std::shared_ptr<const ProfileFile> tour_file;

  bool abstract() const { return !world.has_value(); }
};

// Reads and validates a scenario. Throws InputError (file, line, column, what
// was expected) on any problem, unknown keys included. Worlds are limited to
// kMaxGridCells (2^26 cells, e.g. 8192 x 8192; sim/grid.hpp) and sides to
// kMaxGridSide, so a huge size is an InputError, never a bad_alloc or an OOM.
// A Moving AI map (a path ending in ".map") is read as the scenario
// scenario_text gives it.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& text, const std::string& file);

// The text of the scenario at `path`: the file's own, or, for a Moving AI
// map (a path ending in ".map"), the scenario of that map with the defaults
// of any map world,
//     world: {map: FILE}
//     deliveries: 12          (kMapScenarioDeliveries)
// named for the map, seed 1, scheduler pr1, `profile: auto` (and, as on any
// map world, planner alt and landmark tours); so a map can be
// given wherever a scenario is (`courier compare maps/*.map --set
// deliveries=25`). A map that cannot be read is an InputError naming it.
inline constexpr int kMapScenarioDeliveries = 12;
std::string scenario_text(const std::string& path);

// A file a scenario is made of, with a digest of its bytes (FileCache::hash).
struct ScenarioInput {
  std::string role;  // "scenario", "profile" (any profile file) or "map"
  std::string path;  // as read: the scenario's as given, the others resolved against it
  std::string digest;
};

// load_scenario that also lists what the scenario is made of: the scenario
// file, every profile file it names (`profile: {file: F}`, `tour_profile:
// {file: F}`, and the files those name), and its map (read once more here to
// hash it). Each file once, in the order read. The inputs of a job's
// fingerprint (tools/experiments/batch.hpp).
Scenario load_scenario(const std::string& path, std::vector<ScenarioInput>& inputs);

class FileReadLog;
// Appends to `inputs` the files `log` saw while a scenario was read, as
// load_scenario(path, inputs) lists them: the first read is the scenario,
// then each map and profile file once, in the order read.
void list_scenario_inputs(const FileReadLog& log, std::vector<ScenarioInput>& inputs);

// The bytes of a grid scenario's map file (WorldSpec::map_file). A file
// that cannot be read (missing, a directory, a device) is an InputError
// naming the scenario, the line of its `world: {map: ...}` and the map.
std::string read_scenario_map(const Scenario& scenario);

// Builds the world a grid scenario describes: the grid (generated from the
// seed or loaded), the start and the deliveries, all free and mutually
// reachable. Throws InputError when that cannot hold (blocked or unreachable
// given cells, too few free cells).
World build_world(const Scenario& scenario);

}  // namespace courier
