// Moving AI .map and .scen files: every shipped file loads and agrees with an
// independent reading of its text; malformed input is an InputError naming
// the file and line.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "sim/bfs.hpp"
#include "sim/input_error.hpp"
#include "sim/map_file.hpp"
#include "sim/world_generator.hpp"
#include "tools/scenario/map_files.hpp"

using namespace courier;
namespace fs = std::filesystem;

namespace {

const fs::path kMovingAi = fs::path(COURIER_DATA_DIR) / "movingai";

std::vector<fs::path> files_ending(const std::string& suffix) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(kMovingAi)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The header and terrain counts read with iostreams, sharing no code with
// parse_map.
struct RawMap {
  int height = 0;
  int width = 0;
  std::size_t free_chars = 0;  // '.', 'G', 'S'
  std::size_t at_chars = 0;    // '@'
};

RawMap read_raw(const fs::path& path) {
  std::istringstream in(slurp(path));
  RawMap raw;
  std::string word;
  in >> word >> word;                                     // type octile
  in >> word >> raw.height >> word >> raw.width >> word;  // height H width W map
  char c = 0;
  while (in.get(c)) {
    raw.free_chars += (c == '.' || c == 'G' || c == 'S') ? 1 : 0;
    raw.at_chars += c == '@' ? 1 : 0;
  }
  return raw;
}

// The what() of the InputError that `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string map_error(const std::string& text) {
  return error_of([&] { parse_map(text, "bad.map"); });
}

std::string scen_error(const std::string& text) {
  return error_of([&] { parse_scen(text, "bad.scen"); });
}

struct TempDir {
  courier::testing::ScratchDir scratch{"courier_map_file_test"};
  fs::path path = scratch.path();
};

}  // namespace

TEST_CASE("every shipped .map loads with its header's size and the file's count of free cells") {
  const auto maps = files_ending(".map");
  CHECK(maps.size() == 30);  // data README: 16 random, 4 street, 2 room, 6 dao, maze, mapf
  for (const auto& path : maps) {
    CAPTURE(path.string());
    const Grid grid = load_map(path.string());
    const RawMap raw = read_raw(path);
    CHECK(grid.width() == raw.width);
    CHECK(grid.height() == raw.height);
    CHECK(grid.free_count() == raw.free_chars);
    if (path.filename().string().rfind("random512-20-", 0) == 0) {
      CHECK(raw.at_chars == 52428);  // exactly 20 % of 512 x 512 (data README)
    }
  }
}

TEST_CASE("format_map and parse_map round-trip random grids and shipped maps") {
  for (int s = 0; s < 50; ++s) {
    const Grid g = random_grid(1 + s % 13, 1 + s % 5, 0.02 * s, static_cast<std::uint64_t>(s));
    CHECK(parse_map(format_map(g), "round.map") == g);
  }
  const Grid berlin = load_map((kMovingAi / "street" / "Berlin_0_256.map").string());
  CHECK(parse_map(format_map(berlin), "berlin.map") == berlin);
  const Grid tiny = parse_map("type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n", "tiny.map");
  CHECK(format_map(tiny) == "type octile\nheight 2\nwidth 3\nmap\n.@@\n..@\n");
}

TEST_CASE("save_map writes a file that load_map reads back, leaving no temporary behind") {
  TempDir dir;
  const std::string path = (dir.path / "saved.map").string();
  const Grid g = random_grid(37, 23, 0.3, 4);
  save_map(g, path);
  CHECK(load_map(path) == g);
  const Grid h = random_grid(5, 6, 0.5, 5);
  save_map(h, path);  // replaces the old map
  CHECK(load_map(path) == h);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK(error_of([&] {
          save_map(g, (dir.path / "no" / "such" / "dir.map").string());
        }).find("dir.map") != std::string::npos);
}

TEST_CASE("every shipped .scen loads, with pairs in bounds, free and connected on their map") {
  const auto scens = files_ending(".scen");
  CHECK(scens.size() == 30);
  std::size_t problems = 0;
  for (const auto& path : scens) {
    CAPTURE(path.string());
    const auto scen = load_scen(path.string());
    REQUIRE_FALSE(scen.empty());
    problems += scen.size();
    std::map<std::string, std::pair<Grid, std::vector<int>>> maps;  // grid, component labels
    for (const ScenProblem& p : scen) {
      auto it = maps.find(p.map);
      if (it == maps.end()) {
        Grid g = load_map((path.parent_path() / p.map).string());
        std::vector<int> labels = component_labels(g);
        it = maps.emplace(p.map, std::pair{std::move(g), std::move(labels)}).first;
      }
      const auto& [g, labels] = it->second;
      REQUIRE(p.width == g.width());
      REQUIRE(p.height == g.height());
      REQUIRE(g.free(p.start));
      REQUIRE(g.free(p.goal));
      // Every problem is solvable, so both ends lie in one component.
      REQUIRE(labels[g.index(p.start)] == labels[g.index(p.goal)]);
    }
  }
  CHECK(problems == 55589);  // data README: 55,589 problems in the 30 files
}

TEST_CASE("the free cells of the artificial Moving AI maps form a single component") {
  // The data README: in the random, room and MAPF maps, 'T' marks unreachable
  // pockets, so with 'T' blocked all remaining free cells are connected.
  for (const auto& path : files_ending(".map")) {
    const std::string folder = path.parent_path().filename().string();
    if (folder != "random" && folder != "room" && folder != "mapf" && folder != "maze") continue;
    CAPTURE(path.string());
    const std::vector<int> labels = component_labels(load_map(path.string()));
    CHECK(*std::max_element(labels.begin(), labels.end()) == 0);
  }
}

TEST_CASE("4-connected BFS lengths on shipped scenarios lie between the octile bounds") {
  // Replacing each diagonal of an octile path by two straight moves gives
  // max(octile, manhattan) <= L4 <= sqrt(2) * octile (data README).
  const char* sanitized = std::getenv("COURIER_SANITIZED");
  const std::size_t stride = sanitized && std::string(sanitized) == "1" ? 2000 : 500;
  for (const auto& path : files_ending(".scen")) {
    CAPTURE(path.string());
    const auto scen = load_scen(path.string());
    const Grid g = load_map((path.parent_path() / scen.front().map).string());
    for (std::size_t i = 0; i < scen.size(); i += stride) {
      const ScenProblem& p = scen[i];
      CAPTURE(i);
      const int l4 = bfs_distance(g, p.start, p.goal);
      CHECK(l4 >= manhattan(p.start, p.goal));
      CHECK(l4 >= p.optimal_length - 1e-4);
      CHECK(l4 <= std::sqrt(2.0) * p.optimal_length + 1e-4);
    }
  }
}

TEST_CASE("parse_map accepts CRLF line endings, other terrain letters and trailing blank lines") {
  const Grid g = parse_map("type octile\r\nheight 2\r\nwidth 2\r\nmap\r\n.T\r\n@G\r\n\r\n", "crlf");
  CHECK(g.width() == 2);
  CHECK(g.height() == 2);
  CHECK(g.free({0, 0}));
  CHECK(g.blocked({1, 0}));
  CHECK(g.blocked({0, 1}));
  CHECK(g.free({1, 1}));
  CHECK(parse_map("type octile\nwidth 2\nheight 1\nmap\n.S", "no-final-newline") ==
        parse_map("type octile\nheight 1\nwidth 2\nmap\n..\n", "ok"));
}

TEST_CASE("malformed maps give InputErrors naming the file, the line and what was expected") {
  CHECK(map_error("").find("bad.map:1: empty file") == 0);
  CHECK(map_error("type\nheight 1\nwidth 1\nmap\n.\n").find("bad.map:1: expected") == 0);
  CHECK(map_error("version 1\n").find("'type octile'") != std::string::npos);
  // Old-Mac line ends: one long first line, quoted without raw control bytes.
  const std::string cr_only = map_error("type octile\rheight 1\rwidth 1\rmap\r.\r");
  CHECK(cr_only.find("bad.map:1: expected") == 0);
  CHECK(cr_only.find("'type octile\\x0dheight 1") != std::string::npos);
  CHECK(cr_only.find('\r') == std::string::npos);
  CHECK(map_error("type octile\nheigth 1\nwidth 1\nmap\n.\n").find("bad.map:2: expected") == 0);
  CHECK(map_error("type octile\nheight 1\nheight 1\nmap\n.\n").find("bad.map:3:") == 0);
  CHECK(map_error("type octile\nheight 1\n").find("bad.map:3: file ends in the header") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth 1\nmaps\n.\n").find("bad.map:4: expected") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth 1\n").find("bad.map:4:") == 0);
  // Sizes: zero, negative, not a number, absurd, too many cells in total.
  CHECK(map_error("type octile\nheight 0\nwidth 1\nmap\n").find("bad.map:2: height must be") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth -3\nmap\n").find("bad.map:3: width must be") == 0);
  CHECK(map_error("type octile\nheight 1x\nwidth 1\nmap\n").find("bad.map:2:") == 0);
  CHECK(map_error("type octile\nheight 99999999999999999999\nwidth 1\nmap\n")
            .find("bad.map:2: height must be an integer in 1..65536") == 0);
  CHECK(map_error("type octile\nheight 65536\nwidth 65536\nmap\n")
            .find("bad.map:3: map of 65536x65536 cells is too large") == 0);
  // Rows: too few, too short, too long, a bad character, extra rows.
  CHECK(map_error("type octile\nheight 3\nwidth 2\nmap\n..\n..\n")
            .find("bad.map:7: expected 3 map rows, file ends after 2") == 0);
  CHECK(map_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
            .find("bad.map:6:3: map row has 2 characters, expected 3") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth 3\nmap\n....\n")
            .find("bad.map:5:4: map row has 4 characters, expected 3") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth 3\nmap\n. .\n").find("bad.map:5:2: unexpected") ==
        0);
  CHECK(map_error(std::string("type octile\nheight 1\nwidth 2\nmap\n.\0\n", 36))
            .find("bad.map:5:2: unexpected byte 0x00") == 0);
  CHECK(map_error("type octile\nheight 1\nwidth 1\nmap\n.\n.\n")
            .find("bad.map:6: unexpected text after the 1 map rows") == 0);
}

TEST_CASE("load_map reports missing, empty and directory paths as InputErrors naming the path") {
  TempDir dir;
  const std::string missing = (dir.path / "missing.map").string();
  CHECK(error_of([&] { load_map(missing); }) == missing + ": no such map file");
  const std::string empty = (dir.path / "empty.map").string();
  courier::testing::write_file(empty, "");
  CHECK(error_of([&] { load_map(empty); }).find(empty + ":1: empty file") == 0);
  CHECK(error_of([&] { load_map(dir.path.string()); }).find("is a directory") != std::string::npos);
  CHECK(error_of([&] { load_scen(missing); }) == missing + ": no such scenario file");
}

TEST_CASE("parse_scen reads the nine tab-separated fields") {
  const auto scen = parse_scen(
      "version 1\r\n0\tm.map\t4\t3\t1\t2\t3\t0\t2.41421356\r\n\r\n7\tm.map\t4\t3\t0\t0\t0\t0\t0\n",
      "ok.scen");
  REQUIRE(scen.size() == 2);
  CHECK(scen[0].bucket == 0);
  CHECK(scen[0].map == "m.map");
  CHECK(scen[0].width == 4);
  CHECK(scen[0].height == 3);
  CHECK(scen[0].start == Cell{1, 2});
  CHECK(scen[0].goal == Cell{3, 0});
  CHECK(scen[0].optimal_length == doctest::Approx(2.41421356));
  CHECK(scen[1].bucket == 7);
  CHECK(parse_scen("version 1\n", "none.scen").empty());
}

TEST_CASE("malformed scenario files give InputErrors naming the file, line and column") {
  CHECK(scen_error("").find("bad.scen:1: empty file") == 0);
  CHECK(scen_error("version 2\n").find("bad.scen:1: expected 'version 1'") == 0);
  CHECK(scen_error("version 1\n0\tm.map\t4\t3\t1\t2\t3\t0\n")
            .find("bad.scen:2: expected 9 TAB-separated fields") == 0);
  CHECK(scen_error("version 1\n0 m.map 4 3 1 2 3 0 2.0\n").find("found 1") != std::string::npos);
  CHECK(scen_error("version 1\nx\tm.map\t4\t3\t1\t2\t3\t0\t2\n").find("bad.scen:2:1: bucket") == 0);
  CHECK(scen_error("version 1\n0\tm.map\t0\t3\t1\t2\t3\t0\t2\n")
            .find("bad.scen:2:9: map_width must be an integer in 1..65536") == 0);
  CHECK(scen_error("version 1\n0\tm.map\t4\t3\t4\t2\t3\t0\t2\n")
            .find("bad.scen:2:13: start_x must be an integer in 0..3, got '4'") == 0);
  CHECK(scen_error("version 1\n0\tm.map\t4\t3\t1\t2\t3\t-1\t2\n").find("bad.scen:2:19: goal_y") ==
        0);
  CHECK(scen_error("version 1\n0\tm.map\t4\t3\t1\t2\t3\t0\t-2\n")
            .find("bad.scen:2:21: optimal_length must be a non-negative number") == 0);
  CHECK(scen_error("version 1\n0\tm.map\t4\t3\t1\t2\t3\t0\tnan\n").find("bad.scen:2:21:") == 0);
  CHECK(scen_error("version 1\n0\t\t4\t3\t1\t2\t3\t0\t1\n").find("bad.scen:2:3: empty map name") ==
        0);
}
