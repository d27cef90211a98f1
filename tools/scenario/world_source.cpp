#include "tools/scenario/world_source.hpp"

#include <charconv>

#include "sim/input_error.hpp"
#include "tools/scenario/map_files.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

Grid load_world_grid(const std::string& path) {
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0) return load_map(path);
  const Scenario s = load_scenario(path);
  if (s.abstract()) throw InputError(path, 0, 0, "an abstract scenario (legs) has no world");
  return build_world(s).grid;
}

Cell parse_cell_option(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  auto number = [&](std::string_view part, int& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  Cell c;
  if (comma == std::string::npos || !number(std::string_view(text).substr(0, comma), c.x) ||
      !number(std::string_view(text).substr(comma + 1), c.y))
    throw InputError("", 0, 0, option + ": expected a cell X,Y (two integers), got '" + text + "'");
  return c;
}

}  // namespace courier
