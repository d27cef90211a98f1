#include "tools/experiments/opened_scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "sim/path_planner.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/yaml_reader.hpp"

namespace courier {
namespace {

[[noreturn]] void bad_setting(const std::string& setting, const std::string& message) {
  throw InputError("--set", 0, 0, setting + ": " + message, InputError::Kind::usage);
}

// KEY=VALUE: the dotted key's parts and the value read as YAML.
std::pair<std::vector<std::string>, YAML::Node> read_setting(const std::string& setting) {
  const std::size_t equals = setting.find('=');
  if (equals == std::string::npos) bad_setting(setting, "expected KEY=VALUE");
  std::vector<std::string> key;
  for (std::size_t from = 0;;) {
    const std::size_t dot = std::min(setting.find('.', from), equals);
    key.push_back(setting.substr(from, dot - from));
    if (key.back().empty())
      bad_setting(setting, "expected a dotted KEY (world.width), no empty part");
    if (dot == equals) break;
    from = dot + 1;
  }
  const std::string text = setting.substr(equals + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    bad_setting(setting, "VALUE is not YAML (" + e.msg + ")");
  }
  if (!value.IsDefined() || value.IsNull())
    bad_setting(setting, "expected a VALUE after '=' (a number, a word, [a, b], {k: v})");
  return {key, value};
}

// Sets the node at the setting's key, making the mappings on the way.
void apply_setting(YAML::Node& root, const std::string& setting) {
  const auto [key, value] = read_setting(setting);
  YAML::Node at;
  at.reset(root);
  std::string path;
  for (std::size_t i = 0; i + 1 < key.size(); ++i) {
    path += (path.empty() ? "" : ".") + key[i];
    YAML::Node next = at[key[i]];
    if (!next.IsDefined() || next.IsNull()) {
      at[key[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(at[key[i]]);
    } else if (!next.IsMap()) {
      bad_setting(setting, "`" + path + "` is not a mapping of keys");
    }
    at.reset(next);
  }
  at[key.back()] = value;
}

// The settings an error of the modified scenario is due to: those whose key
// the message locates ("world.width: ...") or names as unknown ("unknown
// key 'widht'"), else all.
std::string blamed(const std::vector<std::string>& set, const std::string& message) {
  std::string named, all;
  for (const std::string& setting : set) {
    const std::string key = setting.substr(0, setting.find('='));
    const std::string last = key.substr(key.rfind('.') + 1);
    all += (all.empty() ? "" : ", ") + setting;
    const bool located = message.compare(0, key.size(), key) == 0 && message.size() > key.size() &&
                         (message[key.size()] == ':' || message[key.size()] == '[');
    if (located || message.find("key '" + last + "'") != std::string::npos)
      named += (named.empty() ? "" : ", ") + setting;
  }
  return named.empty() ? all : named;
}

// The parser's locations are lines of the rewritten text: where the file's
// own nodes were written comes from the file as it is, and a node a setting
// gave has no line.
void keep_file_locations(Scenario& s, const std::optional<Scenario>& file,
                         const std::vector<std::string>& set) {
  auto set_under = [&](const std::string& top) {
    return std::any_of(set.begin(), set.end(), [&](const std::string& setting) {
      return setting.compare(0, top.size(), top) == 0 &&
             (setting[top.size()] == '=' || setting[top.size()] == '.');
    });
  };
  const bool keep_deliveries =
      file && !set_under("deliveries") && file->delivery_cells.size() == s.delivery_cells.size();
  s.deliveries_line = keep_deliveries ? file->deliveries_line : 0;
  for (std::size_t i = 0; i < s.delivery_cells.size(); ++i) {
    s.delivery_cells[i].line = keep_deliveries ? file->delivery_cells[i].line : 0;
    s.delivery_cells[i].column = keep_deliveries ? file->delivery_cells[i].column : 0;
  }
  if (s.start) {
    const bool keep = file && file->start && !set_under("robot");
    s.start->line = keep ? file->start->line : 0;
    s.start->column = keep ? file->start->column : 0;
  }
  if (s.world) {
    const bool keep = file && file->world && !set_under("world");
    s.world->map_line = keep ? file->world->map_line : 0;
    s.world->map_column = keep ? file->world->map_column : 0;
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& set,
                       std::vector<ScenarioInput>* inputs) {
  if (set.empty()) return inputs ? load_scenario(path, *inputs) : load_scenario(path);
  const FileReadLog log;
  const std::string text = scenario_text(path);
  YAML::Node root = YamlReader::parse(text, path).node();  // the file's syntax errors, located
  std::optional<Scenario> file;
  try {
    file = parse_scenario(text, path);
  } catch (const InputError&) {
    // Perhaps a setting mends it (a missing key): the file's error is
    // reported only if the modified scenario fails too.
  }
  if (!root.IsMap()) return parse_scenario(text, path);  // not a scenario: its own error
  for (const std::string& setting : set) apply_setting(root, setting);
  Scenario s;
  try {
    s = parse_scenario(YAML::Dump(root) + "\n", path);
  } catch (const InputError& e) {
    if (!file) parse_scenario(text, path);  // the file's own error, at its line
    const std::string where = InputError(e.file(), e.line(), e.column(), "").what();
    const std::string message = std::string(e.what()).substr(where.size());
    throw InputError("--set", 0, 0, blamed(set, message) + ": " + message, e.kind());
  }
  keep_file_locations(s, file, set);
  if (inputs) {
    if (s.world && !s.world->map_file.empty()) read_scenario_map(s);  // hashed, as load_scenario
    list_scenario_inputs(log, *inputs);
  }
  return s;
}

OpenedScenario open_template(Scenario s, const ScenarioOverrides& overrides,
                             const std::string& simulation) {
  if (!overrides.set.empty())
    throw std::invalid_argument(
        "open_scenario: --set applies to a scenario file, not a parsed one");
  if (overrides.scheduler) {
    if (scheduling::find_scheduler(*overrides.scheduler) == nullptr)
      throw InputError("scheduler", 0, 0,
                       "unknown scheduler '" + *overrides.scheduler +
                           "' (expected one of: " + scheduling::scheduler_list() + ")",
                       InputError::Kind::usage);
    s.scheduler = *overrides.scheduler;
  }
  if (overrides.seed) s.seed = *overrides.seed;
  if (overrides.planner) {
    if (find_path_planner(*overrides.planner) == nullptr)
      throw InputError("planner", 0, 0,
                       "unknown path planner '" + *overrides.planner +
                           "' (expected one of: " + path_planner_list() + ")",
                       InputError::Kind::usage);
    s.planner = *overrides.planner;
  }
  if (!simulation.empty()) require_world(s, simulation);
  OpenedScenario opened;
  if (!s.abstract()) opened.world = build_world(s);
  if (overrides.calibrate_by_default || s.auto_profile)
    resolve_profile(s, opened.world ? &*opened.world : nullptr);
  opened.scenario = std::move(s);
  return opened;
}

OpenedScenario open_template(const std::string& path, const ScenarioOverrides& overrides,
                             const std::string& simulation) {
  ScenarioOverrides rest = overrides;
  rest.set.clear();
  return open_template(load_scenario(path, overrides.set), rest, simulation);
}

namespace {

ResolvedScenario resolved(OpenedScenario opened) {
  return ResolvedScenario(std::move(opened.scenario), std::move(opened.world));
}

}  // namespace

ResolvedScenario open_scenario(Scenario s, const ScenarioOverrides& overrides,
                               const std::string& simulation) {
  return resolved(open_template(std::move(s), overrides, simulation));
}

ResolvedScenario open_scenario(const std::string& path, const ScenarioOverrides& overrides,
                               const std::string& simulation) {
  return resolved(open_template(path, overrides, simulation));
}

}  // namespace courier
