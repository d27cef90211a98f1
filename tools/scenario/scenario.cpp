#include "tools/scenario/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "scheduling/scheduler.hpp"
#include "sim/landmarks.hpp"
#include "sim/path_planner.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"
#include "tools/io/text_file.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scen_file.hpp"
#include "tools/scenario/yaml_reader.hpp"

namespace courier {
namespace {

// A file name relative to the scenario's folder.
std::string resolve_against(const std::string& name, const std::string& scenario_file) {
  std::filesystem::path path = name;
  if (path.is_relative()) path = std::filesystem::path(scenario_file).parent_path() / path;
  return path.lexically_normal().string();
}

constexpr long long kMaxSide = kMaxGridSide;
constexpr long long kMaxCells = static_cast<long long>(kMaxGridCells);

Scenario::PlacedCell read_cell(const YamlReader& node) {
  node.expect_sequence();
  if (node.size() != 2) node.fail("expected a cell [x, y]");
  const Cell cell{static_cast<int>(node.at(0).as_int(0, kMaxSide - 1)),
                  static_cast<int>(node.at(1).as_int(0, kMaxSide - 1))};
  return {cell, node.node().Mark().line + 1, node.node().Mark().column + 1};
}

// `deliveries: {scen: FILE, first: K, count: N}` (tools/scenario/scen_file.hpp):
// the start from row K, the deliveries from the goals of rows K..K+N-1, each
// placed at `scen` for build_world's messages (which cannot fire: they are
// checked on the map here).
void read_scen_deliveries(const YamlReader& node, Scenario& s) {
  node.allow_only({"scen", "first", "count"});
  if (s.world->map_file.empty())
    node.fail("deliveries from a .scen file need a map world (world: {map: FILE.map})");
  if (s.start) node.fail("deliveries: {scen: ...} gives the start too: drop robot.start");
  const YamlReader scen = node["scen"];
  const long long first = node.has("first") ? node["first"].as_int(0, 1 << 30) : 0;
  const long long count = node["count"].as_int(1, 1000000);
  const int line = scen.node().Mark().line + 1, column = scen.node().Mark().column + 1;
  const Grid map = parse_map(read_scenario_map(s), s.world->map_file);
  const ScenCells cells = read_scen_cells(resolve_against(scen.as_string(), s.file), first, count,
                                          map, s.world->map_file, {s.file, line, column});
  s.start = Scenario::PlacedCell{cells.start, line, column};
  for (const Cell& c : cells.deliveries) s.delivery_cells.push_back({c, line, column});
}

WorldSpec read_world(const YamlReader& node, const std::string& scenario_file) {
  node.allow_only({"width", "height", "obstacle_density", "map"});
  WorldSpec world;
  if (node.has("map")) {
    if (node.has("width") || node.has("height") || node.has("obstacle_density"))
      node.fail("give either a map file or width/height/obstacle_density, not both");
    const YamlReader map_node = node["map"];
    std::filesystem::path map = map_node.as_string();
    if (map.is_relative()) map = std::filesystem::path(scenario_file).parent_path() / map;
    world.map_file = map.lexically_normal().string();
    world.map_line = map_node.node().Mark().line + 1;
    world.map_column = map_node.node().Mark().column + 1;
    return world;
  }
  world.width = static_cast<int>(node["width"].as_int(1, kMaxSide));
  world.height = static_cast<int>(node["height"].as_int(1, kMaxSide));
  if (static_cast<long long>(world.width) * world.height > kMaxCells)
    node.fail("world of " + std::to_string(world.width) + " x " + std::to_string(world.height) +
              " cells is too large: it exceeds the limit of " + std::to_string(kMaxCells) +
              " cells (2^26, e.g. 8192 x 8192)");
  if (node.has("obstacle_density")) {
    const YamlReader p = node["obstacle_density"];
    world.obstacle_density = p.as_double();
    if (world.obstacle_density < 0 || world.obstacle_density >= 1)
      p.fail("expected a density in [0, 1), got " + p.node().Scalar());
  }
  return world;
}

// `tour: {distance: manhattan | landmark}` (tour_distance.hpp). Landmark
// distance needs a landmark table: refused with `planning.landmarks: 0`.
void read_tour(const YamlReader& node, Scenario& s) {
  node.expect_map();
  node.allow_only({"distance"});
  if (!node.has("distance")) return;
  const YamlReader v = node["distance"];
  const std::string name = v.as_string();
  if (name == "manhattan")
    s.tour_distance = TourDistance::manhattan;
  else if (name == "landmark")
    s.tour_distance = TourDistance::landmark;
  else
    v.fail("unknown tour distance '" + name + "' (expected manhattan or landmark)");
  if (s.tour_distance == TourDistance::landmark && s.landmarks == 0)
    v.fail("landmark distance needs landmarks, and planning.landmarks is 0");
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  const YamlReader root = YamlReader::parse(text, file);
  if (!root.is_map()) root.fail("a scenario must be a mapping of keys (name, seed, world, ...)");
  root.allow_only({"name", "seed", "world", "robot", "deliveries", "legs", "scheduler", "planner",
                   "planning", "motion", "profile", "tour_profile", "tour"});

  Scenario s;
  s.file = file;
  s.name =
      root.has("name") ? root["name"].as_string() : std::filesystem::path(file).stem().string();
  if (root.has("seed")) s.seed = root["seed"].as_uint64();
  if (root.has("scheduler")) {
    const YamlReader scheduler = root["scheduler"];
    s.scheduler = scheduler.as_string();
    if (scheduling::find_scheduler(s.scheduler) == nullptr)
      scheduler.fail("unknown scheduler '" + s.scheduler +
                     "' (expected one of: " + scheduling::scheduler_list() + ")");
  }
  // Chosen by measurement (docs/model.md, "Defaults on maps"): a world read
  // from a map plans with alt unless the scenario names a planner.
  if (!root.has("planner") && root.has("world") && root["world"].is_map() &&
      root["world"].has("map"))
    s.planner = kMapDefaultPlanner;
  if (root.has("planner")) {
    const YamlReader planner = root["planner"];
    s.planner = planner.as_string();
    if (find_path_planner(s.planner) == nullptr)
      planner.fail("unknown path planner '" + s.planner +
                   "' (expected one of: " + path_planner_list() + ")");
  }
  if (root.has("planning")) {
    const YamlReader planning = root["planning"];
    planning.allow_only(
        {"expansion_cost", "exchange_cost", "carry_over", "monitoring_cost", "landmarks"});
    if (planning.has("carry_over")) s.carry_over = planning["carry_over"].as_bool();
    if (planning.has("landmarks")) {
      const YamlReader v = planning["landmarks"];
      s.landmarks = static_cast<int>(v.as_int(0, kMaxLandmarks));
    }
    if (planning.has("monitoring_cost")) {
      const YamlReader v = planning["monitoring_cost"];
      s.monitoring_cost = v.as_double();
      if (!(s.monitoring_cost >= 0 && std::isfinite(s.monitoring_cost)))
        v.fail("expected a number of seconds >= 0, got " + v.node().Scalar());
    }
    auto positive = [&](const char* key, double& value) {
      if (!planning.has(key)) return;
      const YamlReader v = planning[key];
      value = v.as_double();
      if (!(value > 0)) v.fail("expected a positive number of seconds, got " + v.node().Scalar());
    };
    positive("expansion_cost", s.expansion_cost);
    positive("exchange_cost", s.exchange_cost);
  }
  if (root.has("motion")) {
    const YamlReader motion = root["motion"];
    motion.allow_only({"unplanned_speed_factor", "wall_following_speed_factor"});
    auto factor = [&](const char* key, double& value) {
      if (!motion.has(key)) return;
      const YamlReader v = motion[key];
      value = v.as_double();
      if (!(value > 0) || value > 1)
        v.fail("expected a speed factor in (0, 1], got " + v.node().Scalar());
    };
    factor("unplanned_speed_factor", s.motion.unplanned_speed_factor);
    factor("wall_following_speed_factor", s.motion.wall_following_speed_factor);
  }
  if (root.has("profile")) {
    const YamlReader profile = root["profile"];
    if (profile.is_scalar() && profile.as_string() == "auto") {
      s.auto_profile = true;
    } else if (profile.is_map() && profile.has("file")) {
      profile.allow_only({"file"});
      s.profile_file = std::make_shared<const ProfileFile>(
          load_profile_file(resolve_against(profile["file"].as_string(), file)));
      s.profile = s.profile_file->profile;
    } else {
      s.profile = read_path_profile(profile);
    }
  }
  if (root.has("tour_profile") && root["tour_profile"].is_map() &&
      root["tour_profile"].has("file")) {
    const YamlReader tour = root["tour_profile"];
    tour.allow_only({"file"});
    s.tour_file = std::make_shared<const ProfileFile>(
        load_profile_file(resolve_against(tour["file"].as_string(), file)));
    if (s.tour_file->kappa.empty() || s.tour_file->lambda.empty() || !s.tour_file->domain.width)
      tour["file"].fail("the profile file has no tour_model (kappa, lambda) with its world size");
  } else if (root.has("tour_profile")) {
    s.tour_profile = read_tour_profile(root["tour_profile"]);
    // One t0: the tour profile's exchange_time is the cost of an exchange.
    if (root.has("planning") && root["planning"].has("exchange_cost") &&
        s.exchange_cost != s.tour_profile->exchange_time())
      root["planning"]["exchange_cost"].fail(
          "differs from tour_profile.exchange_time; they are the same t0 (give one)");
    s.exchange_cost = s.tour_profile->exchange_time();
  }

  if (root.has("world") == root.has("legs"))
    root.fail("a scenario needs either 'world' (a grid scenario) or 'legs' (an abstract one)");

  if (root.has("legs")) {
    for (const char* key : {"robot", "deliveries", "tour"})
      if (root.has(key))
        root[key].fail("an abstract scenario (with 'legs') has no '" + std::string(key) + "'");
    const YamlReader legs = root["legs"];
    legs.expect_sequence();
    if (legs.size() == 0) legs.fail("expected at least one leg distance");
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const YamlReader d = legs.at(i);
      const double value = d.as_double();
      if (value < 0) d.fail("a leg distance must be non-negative, got " + d.node().Scalar());
      s.legs.push_back(value);
    }
    return s;
  }

  s.world = read_world(root["world"], file);
  if (root.has("tour")) read_tour(root["tour"], s);
  if (root.has("robot")) {
    const YamlReader robot = root["robot"];
    robot.allow_only({"start", "speed"});
    if (robot.has("start")) s.start = read_cell(robot["start"]);
    if (robot.has("speed")) {
      const YamlReader v = robot["speed"];
      s.speed = v.as_double();
      if (!(s.speed > 0)) v.fail("speed must be positive, got " + v.node().Scalar());
    }
  }
  const YamlReader deliveries = root["deliveries"];
  s.deliveries_line = deliveries.node().Mark().line + 1;
  if (deliveries.is_scalar()) {
    s.delivery_count = static_cast<int>(deliveries.as_int(1, 1000000));
  } else if (deliveries.is_map()) {
    read_scen_deliveries(deliveries, s);
  } else {
    deliveries.expect_sequence();
    if (deliveries.size() == 0) deliveries.fail("expected at least one delivery");
    for (std::size_t i = 0; i < deliveries.size(); ++i)
      s.delivery_cells.push_back(read_cell(deliveries.at(i)));
  }
  return s;
}

std::string scenario_text(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".map") return YamlReader::read_file(path);
  read_text_file(path, "map file", kMaxMapBytes);  // missing, a directory, a device: named
  // The map key is resolved against the scenario's folder, the map's own.
  std::string name;
  for (const char c : std::filesystem::path(path).filename().string()) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 32 || byte == 127) {  // YAML's double-quoted escapes
      name += fmt::format("\\x{:02x}", byte);
      continue;
    }
    if (c == '"' || c == '\\') name += '\\';
    name += c;
  }
  return "world: {map: \"" + name + "\"}\ndeliveries: " + std::to_string(kMapScenarioDeliveries) +
         "\n";
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(scenario_text(path), path);
}

Scenario load_scenario(const std::string& path, std::vector<ScenarioInput>& inputs) {
  const FileReadLog log;
  Scenario s = load_scenario(path);
  if (s.world && !s.world->map_file.empty()) read_scenario_map(s);
  list_scenario_inputs(log, inputs);
  return s;
}

void list_scenario_inputs(const FileReadLog& log, std::vector<ScenarioInput>& inputs) {
  std::vector<ScenarioInput> read;
  for (const FileReadLog::Read& r : log.reads()) {
    const std::string role = read.empty()            ? "scenario"
                             : r.what == "map file"  ? "map"
                             : r.what == "scen file" ? "scen"
                                                     : "profile";
    const auto same = [&](const ScenarioInput& i) { return i.role == role && i.path == r.path; };
    if (std::none_of(read.begin(), read.end(), same)) read.push_back({role, r.path, r.digest});
  }
  inputs.insert(inputs.end(), read.begin(), read.end());
}

std::string read_scenario_map(const Scenario& s) {
  const WorldSpec& spec = *s.world;
  try {
    return read_text_file(spec.map_file, "map file", kMaxMapBytes);
  } catch (const InputError& e) {  // "MAP: no such map file", located at the scenario's `map`
    throw InputError(s.file, spec.map_line, spec.map_column, "world.map: " + std::string(e.what()),
                     e.kind());
  }
}

World build_world(const Scenario& s) {
  const WorldSpec& spec = *s.world;
  Grid grid = spec.map_file.empty()
                  ? random_grid(spec.width, spec.height, spec.obstacle_density, s.seed)
                  : parse_map(read_scenario_map(s), spec.map_file);
  Rng rng(s.seed ^ 0x9e3779b97f4a7c15ULL);  // locations: a stream apart from the grid's
  if (s.delivery_cells.empty() && !s.start) {
    try {
      return place_locations(std::move(grid), s.delivery_count, rng);
    } catch (const InputError& e) {  // it knows no file: locate it at `deliveries`
      throw InputError(s.file, s.deliveries_line, 0, e.what(), e.kind());
    }
  }

  // Given cells must be on the map, free, distinct and in one component.
  const std::vector<int> labels = component_labels(grid);
  auto check = [&](const Scenario::PlacedCell& c, const std::string& what) {
    const std::string at =
        what + " (" + std::to_string(c.cell.x) + ", " + std::to_string(c.cell.y) + ")";
    if (!grid.in_bounds(c.cell))
      throw InputError(s.file, c.line, c.column,
                       at + " is outside the " + std::to_string(grid.width()) + " x " +
                           std::to_string(grid.height()) + " world");
    if (grid.blocked(c.cell)) throw InputError(s.file, c.line, c.column, at + " is a blocked cell");
  };
  std::vector<Scenario::PlacedCell> given;
  if (s.start) given.push_back(*s.start);
  given.insert(given.end(), s.delivery_cells.begin(), s.delivery_cells.end());
  for (std::size_t i = 0; i < given.size(); ++i) {
    const bool is_start = s.start && i == 0;
    check(given[i], is_start ? "robot.start" : "delivery");
    const int label = labels[grid.index(given[i].cell)];
    if (label != labels[grid.index(given[0].cell)])
      throw InputError(s.file, given[i].line, given[i].column,
                       "delivery (" + std::to_string(given[i].cell.x) + ", " +
                           std::to_string(given[i].cell.y) + ") cannot be reached from " +
                           (s.start ? "the start" : "the first delivery"));
  }

  World world;
  const int component = labels[grid.index(given[0].cell)];
  std::set<std::size_t> taken;
  for (const auto& c : given)
    if (!taken.insert(grid.index(c.cell)).second)
      throw InputError(s.file, c.line, c.column,
                       "cell (" + std::to_string(c.cell.x) + ", " + std::to_string(c.cell.y) +
                           ") is given twice (start and deliveries must be distinct)");
  std::vector<Cell> pool;  // free cells of the component not yet taken, row-major
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (labels[i] == component && !taken.contains(i)) pool.push_back(grid.cell(i));
  auto draw = [&]() {
    const std::size_t k = rng.below(pool.size());
    const Cell c = pool[k];
    pool[k] = pool.back();
    pool.pop_back();
    return c;
  };

  const std::size_t wanted = s.delivery_cells.empty() ? s.delivery_count : 0;
  if (pool.size() < wanted + (s.start ? 0 : 1))
    throw InputError(s.file, s.deliveries_line, 0,
                     "the component holding the given cells has " + std::to_string(pool.size()) +
                         " other free cells; the scenario needs " +
                         std::to_string(wanted + (s.start ? 0 : 1)));
  world.start = s.start ? s.start->cell : draw();
  for (const auto& c : s.delivery_cells) world.deliveries.push_back(c.cell);
  for (std::size_t i = 0; i < wanted; ++i) world.deliveries.push_back(draw());
  world.grid = std::move(grid);
  return world;
}

}  // namespace courier
