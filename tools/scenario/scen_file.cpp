#include "tools/scenario/scen_file.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string_view>

#include "sim/input_error.hpp"
#include "sim/map_file.hpp"
#include "sim/world_generator.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

// The line (from 1) of each row: parse_scen skips blank lines (spaces and
// tabs, after a final '\r'), so the rows are the other lines after the first.
std::vector<int> row_lines(std::string_view text) {
  std::vector<int> lines;
  int number = 0;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    std::string_view line = text.substr(from, end - from);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (++number > 1 && line.find_first_not_of(" \t") != std::string_view::npos)
      lines.push_back(number);
    from = end + 1;
  }
  return lines;
}

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string cell_text(const Cell& c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

}  // namespace

ScenCells read_scen_cells(const std::string& file, long long first, long long count,
                          const Grid& map, const std::string& map_file, const ScenWhere& where) {
  const auto fail = [&](const std::string& message, InputError::Kind kind) {
    throw InputError(where.scenario, where.line, where.column, message, kind);
  };
  std::string text;
  std::vector<ScenProblem> all;
  try {
    text = read_text_file(file, "scen file", kMaxMapBytes);
    all = parse_scen(text, file);
  } catch (const InputError& e) {  // "FILE.scen:LINE: why", located at the scenario's `scen`
    fail("deliveries.scen: " + std::string(e.what()), e.kind());
  }
  const std::vector<int> lines = row_lines(text);
  if (lines.size() != all.size())
    throw std::logic_error("read_scen_cells: the rows of " + file + " counted two ways differ");
  const auto rows = static_cast<long long>(all.size());
  if (first + count > rows)
    fail("deliveries: rows " + std::to_string(first) + ".." + std::to_string(first + count - 1) +
             " of " + file + " wanted, but it has " + std::to_string(rows) + " rows (0.." +
             std::to_string(rows - 1) + ")",
         InputError::Kind::value);
  const std::vector<int> labels = component_labels(map);
  ScenCells cells;
  std::map<Cell, std::string> taken;  // cell -> the row that gave it, for repeats
  for (long long i = first; i < first + count; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const ScenProblem& p = all[at];
    const std::string row = file + ":" + std::to_string(lines[at]);
    if (file_name(p.map) != file_name(map_file))
      fail("deliveries: " + row + " is a problem on " + p.map + ", but the world's map is " +
               file_name(map_file),
           InputError::Kind::value);
    if (p.width != map.width() || p.height != map.height())
      fail("deliveries: " + row + " is for a " + std::to_string(p.width) + " x " +
               std::to_string(p.height) + " map, but the world's is " +
               std::to_string(map.width()) + " x " + std::to_string(map.height()),
           InputError::Kind::value);
    // The first row gives the start as well; parse_scen kept both in width x height.
    auto check = [&](const Cell& c, const std::string& what) {
      if (map.blocked(c)) fail(what + " is a blocked cell", InputError::Kind::value);
      if (const auto [was, fresh] = taken.emplace(c, row); !fresh)
        fail(what + " is given twice (first at " + was->second +
                 "; start and deliveries must be distinct)",
             InputError::Kind::value);
      if (labels[map.index(c)] != labels[map.index(cells.start)])
        fail(what + " cannot be reached from the start", InputError::Kind::value);
    };
    if (i == first) {
      cells.start = p.start;
      check(p.start, "the start " + cell_text(p.start) + " from " + row + " (its start)");
    }
    check(p.goal, "delivery " + cell_text(p.goal) + " from " + row + " (its goal)");
    cells.deliveries.push_back(p.goal);
  }
  return cells;
}

}  // namespace courier
