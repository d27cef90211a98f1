#include "tools/scenario/map_files.hpp"

#include "tools/io/text_file.hpp"

namespace courier {

Grid load_map(const std::string& path) {
  return parse_map(read_text_file(path, "map file", kMaxMapBytes), path);
}

std::vector<ScenProblem> load_scen(const std::string& path) {
  return parse_scen(read_text_file(path, "scenario file", kMaxMapBytes), path);
}

void save_map(const Grid& grid, const std::string& path) {
  write_file_atomically(path, format_map(grid));
}

}  // namespace courier
