// Every error path of the real `courier` binary, as a user meets it: bad
// files (missing, unreadable, a directory, empty, malformed, wrong types,
// values out of range, impossible worlds, huge worlds) and bad command lines
// (unknown options and subcommands, missing arguments, bad option values)
// for every subcommand. Each one exits with status exactly 2, no signal,
// writes exactly one line on stderr naming the file:line (file inputs) or the
// option (arguments), and writes nothing on stdout. Under the sanitizer build
// the binary is instrumented too, so a leak on an error path fails here.
// (cli_test.cpp checks a few of these in-process; this is the full matrix.)
#include <doctest/doctest.h>

#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct Run {
  bool signaled = false;
  int status = -1;  // exit status when !signaled
  std::string out;
  std::string err;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch directory, removed with everything in it.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "courier_error_test_XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path = pattern;
    fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
  }
  ~ScratchDir() {
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
      fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    courier::testing::write_file(path / name, text);
    return (path / name).string();
  }
  std::string str() const { return path.string(); }
};

// Runs the binary with `args`, stdin from /dev/null, stdout and stderr to
// files. unprivileged: when the tests run as root, drop to nobody (uid/gid
// 65534) first, so that permissions hold (a chmod 000 file is unreadable);
// any other user is unprivileged already and runs it as itself.
Run run_courier(const std::vector<std::string>& args, bool unprivileged = false) {
  const bool drop = unprivileged && ::geteuid() == 0;
  const ScratchDir io;
  const std::string out = (io.path / "stdout").string();
  const std::string err = (io.path / "stderr").string();
  std::vector<std::string> argv_text{COURIER_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int in_fd = ::open("/dev/null", O_RDONLY);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(120);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    if (drop && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0))
      ::_exit(121);
    ::alarm(120);  // an error path that runs on instead (a whole calibration, say) fails, not hangs
    ::execv(argv[0], argv.data());
    ::_exit(122);
  }
  int raw = 0;
  REQUIRE(::waitpid(pid, &raw, 0) == pid);
  Run r;
  r.signaled = WIFSIGNALED(raw);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// stderr without its "courier: note: " lines (a first-use calibration says
// it is calibrating before the scenario's error can show).
std::string without_notes(const std::string& err) {
  std::string kept;
  std::size_t begin = 0;
  while (begin < err.size()) {
    const std::size_t end = std::min(err.find('\n', begin), err.size() - 1) + 1;
    const std::string line = err.substr(begin, end - begin);
    if (line.rfind("courier: note: ", 0) != 0) kept += line;
    begin = end;
  }
  return kept;
}

// The error contract: status 2, no signal, one line on stderr (besides
// notes) containing `where` (file:line:, or the option) and `what`, nothing
// on stdout.
void expect_error(const std::vector<std::string>& args, const std::string& where,
                  const std::string& what = "", bool unprivileged = false) {
  std::string command = "courier";
  for (const auto& a : args) command += " " + a;
  CAPTURE(command);
  const Run r = run_courier(args, unprivileged);
  CAPTURE(r.err);
  CHECK_FALSE(r.signaled);
  CHECK(r.status == 2);
  const std::string err = without_notes(r.err);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK((!err.empty() && err.back() == '\n'));
  CHECK(err.rfind("courier: ", 0) == 0);
  CHECK(err.find(where) != std::string::npos);
  CHECK(err.find(what) != std::string::npos);
  CHECK(r.out.empty());
}

const std::string kMap = std::string(COURIER_DATA_DIR) + "/movingai/mapf/random-32-32-20.map";
const std::string kTsp = std::string(COURIER_DATA_DIR) + "/tsplib/burma14.tsp";
const std::string kDefault = std::string(COURIER_SOURCE_DIR) + "/scenarios/default.yaml";

// A 5 x 3 map: a wall in column 2 cuts off the right two columns; (2, 0) blocked.
const std::string kWalledMap = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";

struct BadScenario {
  const char* name;
  const char* yaml;
  const char* where;  // appended to the file name: ":line:" or ":line:column:"
  const char* what;
};

// Grid scenarios every world-reading subcommand (run, step, plan, path)
// must refuse. `walled.map` is kWalledMap next to the scenario.
const BadScenario kBadScenarios[] = {
    {"malformed YAML: an unclosed bracket", "world: [1, 2\ndeliveries: 2\n", ":", "malformed YAML"},
    {"malformed YAML: a tab indentation", "world:\n\twidth: 8\n\theight: 8\ndeliveries: 2\n",
     ":2:", "malformed YAML"},
    {"a missing key in a flow mapping", "world: {width: 8,, height: 8}\ndeliveries: 2\n",
     ":1:18:", "expected a key name"},
    {"not a mapping", "- 1\n- 2\n", ":1:1:", "mapping"},
    {"a string for width", "world: {width: eight, height: 8}\ndeliveries: 2\n",
     ":1:16:", "world.width: expected an integer"},
    {"a fraction for width", "world: {width: 8.5, height: 8}\ndeliveries: 2\n",
     ":1:16:", "expected an integer"},
    {"a list for seed", "seed: [1, 2]\nworld: {width: 8, height: 8}\ndeliveries: 2\n",
     ":1:7:", "seed: expected a non-negative integer"},
    {"a negative seed", "seed: -1\nworld: {width: 8, height: 8}\ndeliveries: 2\n", ":1:7:", "seed"},
    {"an unknown key in deliveries' mapping (scen, first, count)",
     "world: {width: 8, height: 8}\ndeliveries: {n: 2}\n",
     ":2:14:", "deliveries: unknown key 'n' (expected one of: scen, first, count)"},
    {"a string for density",
     "world: {width: 8, height: 8, obstacle_density: lots}\ndeliveries: 2\n",
     ":1:48:", "expected a number"},
    {"a negative width", "world: {width: -8, height: 8}\ndeliveries: 2\n", ":1:16:", "world.width"},
    {"a zero height", "world: {width: 8, height: 0}\ndeliveries: 2\n", ":1:27:", "world.height"},
    {"a negative height", "world:\n  width: 8\n  height: -3\ndeliveries: 2\n",
     ":3:11:", "world.height"},
    {"a density below 0", "world: {width: 8, height: 8, obstacle_density: -0.1}\ndeliveries: 2\n",
     ":1:48:", "[0, 1)"},
    {"a density of 1", "world: {width: 8, height: 8, obstacle_density: 1}\ndeliveries: 2\n",
     ":1:48:", "[0, 1)"},
    {"a density above 1", "world: {width: 8, height: 8, obstacle_density: 1.5}\ndeliveries: 2\n",
     ":1:48:", "[0, 1)"},
    {"a density of NaN", "world: {width: 8, height: 8, obstacle_density: .nan}\ndeliveries: 2\n",
     ":1:48:", "finite"},
    {"a zero speed", "world: {width: 8, height: 8}\nrobot: {speed: 0}\ndeliveries: 2\n",
     ":2:16:", "speed must be positive"},
    {"a negative speed", "world: {width: 8, height: 8}\nrobot: {speed: -2}\ndeliveries: 2\n",
     ":2:16:", "speed must be positive"},
    {"an infinite speed", "world: {width: 8, height: 8}\nrobot: {speed: .inf}\ndeliveries: 2\n",
     ":2:16:", "finite"},
    {"a negative expansion cost",
     "world: {width: 8, height: 8}\nplanning: {expansion_cost: -0.3}\ndeliveries: 2\n",
     ":2:28:", "planning.expansion_cost"},
    {"a zero expansion cost",
     "world: {width: 8, height: 8}\nplanning: {expansion_cost: 0}\ndeliveries: 2\n",
     ":2:28:", "planning.expansion_cost"},
    {"zero deliveries", "world: {width: 8, height: 8}\ndeliveries: 0\n", ":2:13:", "deliveries"},
    {"an empty delivery list", "world: {width: 8, height: 8}\ndeliveries: []\n",
     ":2:13:", "at least one delivery"},
    {"a delivery that is not a cell", "world: {width: 8, height: 8}\ndeliveries: [[1, 2, 3]]\n",
     ":2:14:", "[x, y]"},
    {"more deliveries than free cells",
     "world: {width: 3, height: 3, obstacle_density: 0.0}\ndeliveries: 9\n", ":2:", "free cells"},
    {"more deliveries than cells of the start's component",
     "world: {map: walled.map}\nrobot: {start: [0, 0]}\ndeliveries: 6\n", ":3:", "free cells"},
    {"more deliveries than free cells on a full world",
     "world: {width: 4, height: 4, obstacle_density: 0.99}\ndeliveries: 3\n", ":2:", "free cells"},
    {"deliveries in a walled-off region",
     "world: {map: walled.map}\nrobot: {start: [0, 0]}\ndeliveries: [[1, 1], [4, 2]]\n",
     ":3:22:", "cannot be reached"},
    {"deliveries walled off from each other",
     "world: {map: walled.map}\ndeliveries: [[0, 0], [3, 1]]\n", ":2:22:", "cannot be reached"},
    {"a start on a blocked cell",
     "world: {map: walled.map}\nrobot:\n  start: [2, 0]\ndeliveries: [[0, 0]]\n",
     ":3:10:", "blocked"},
    {"a start off the map", "world: {map: walled.map}\nrobot: {start: [5, 0]}\ndeliveries: 1\n",
     ":2:16:", "outside the 5 x 3 world"},
    {"a start off a random world",
     "world: {width: 8, height: 8}\nrobot: {start: [3, 8]}\ndeliveries: 1\n",
     ":2:16:", "outside the 8 x 8 world"},
    {"a negative start", "world: {width: 8, height: 8}\nrobot: {start: [-1, 0]}\ndeliveries: 1\n",
     ":2:17:", "robot.start[0]"},
    {"a delivery given twice",
     "world: {width: 8, height: 8, obstacle_density: 0}\n"
     "deliveries: [[1, 1], [1, 1]]\n",
     ":2:22:", "given twice"},
    {"a width of 1e9", "world: {width: 1e9, height: 8}\ndeliveries: 2\n", ":1:16:", "world.width"},
    {"a world of 100000 x 100000", "world: {width: 100000, height: 100000}\ndeliveries: 2\n",
     ":1:16:", "65536"},
    {"a world of 65536 x 65536", "world: {width: 65536, height: 65536}\ndeliveries: 2\n",
     ":1:8:", "exceeds the limit of 67108864 cells"},
    {"a world of 8193 x 8193", "world: {width: 8193, height: 8193}\ndeliveries: 2\n",
     ":1:8:", "exceeds the limit of 67108864 cells"},
    {"an unknown top-level key", "world: {width: 8, height: 8}\ndeliveries: 2\nspeed: 3\n",
     ":3:1:", "unknown key 'speed'"},
    {"an unknown world key",
     "world:\n  width: 8\n  height: 8\n  obstacle_densty: 0.2\ndeliveries: 2\n",
     ":4:3:", "unknown key 'obstacle_densty'"},
    {"an unknown robot key", "world: {width: 8, height: 8}\nrobot: {sped: 1}\ndeliveries: 2\n",
     ":2:9:", "unknown key 'sped'"},
    {"an unknown planning key",
     "world: {width: 8, height: 8}\nplanning: {cost: 1}\ndeliveries: 2\n",
     ":2:12:", "unknown key 'cost'"},
    {"an unknown scheduler", "scheduler: pr9\nworld: {width: 8, height: 8}\ndeliveries: 2\n",
     ":1:12:", "unknown scheduler 'pr9'"},
    {"a missing world and legs", "deliveries: 2\n", ":", "either 'world'"},
    {"missing deliveries", "world: {width: 8, height: 8}\n",
     ":1:1:", "missing required key 'deliveries'"},
    {"both a map and a size", "world: {map: walled.map, width: 8}\ndeliveries: 2\n",
     ":1:8:", "not both"},
    {"a missing map file", "world: {map: no-such.map}\ndeliveries: 2\n", "no-such.map",
     "no such map file"},
    {"a malformed map file", "world: {map: bad.map}\ndeliveries: 2\n",
     "bad.map:5:2:", "unexpected byte 0x09"},
    {"a map file declaring an absurd size", "world: {map: huge.map}\ndeliveries: 2\n",
     "huge.map:3:", "too large (limit 67108864 cells)"},
    {"a map file declaring a side beyond the limit", "world: {map: wide.map}\ndeliveries: 2\n",
     "wide.map:3:", "width must be an integer in 1..65536"},
    {"a map file that is a device", "world: {map: /dev/zero}\ndeliveries: 2\n", "/dev/zero",
     "is a device"},
    {"a missing profile file",
     "world: {width: 8, height: 8}\nprofile: {file: no-such.yaml}\n"
     "deliveries: 2\n",
     "no-such.yaml", "no such YAML file"},
    {"a malformed profile file",
     "world: {width: 8, height: 8}\nprofile: {file: bad-profile.yaml}\n"
     "deliveries: 2\n",
     "bad-profile.yaml:2:", "profile"},
    {"a non-convex profile",
     "world: {width: 8, height: 8}\n"
     "profile: {breakpoints: [[0, 2], [1, 1.5], [2, 0.5]]}\ndeliveries: 2\n",
     ":2:", "convex"},
    {"a profile of the wrong type", "world: {width: 8, height: 8}\nprofile: fast\ndeliveries: 2\n",
     ":2:10:", "expected a mapping"},
    {"an unknown tour distance",
     "world: {width: 8, height: 8}\ndeliveries: 2\n"
     "tour: {distance: euclid}\n",
     ":3:18:", "tour.distance: unknown tour distance 'euclid' (expected manhattan or landmark)"},
    {"landmark tours without landmarks",
     "world: {map: walled.map}\ndeliveries: 2\nplanning: {landmarks: 0}\n"
     "tour: {distance: landmark}\n",
     ":4:18:", "tour.distance: landmark distance needs landmarks, and planning.landmarks is 0"},
};

// The files the scenarios above refer to, next to them.
void write_side_files(const ScratchDir& dir) {
  dir.write("walled.map", kWalledMap);
  dir.write("bad.map", "type octile\nheight 2\nwidth 3\nmap\n.\t.\n...\n");
  dir.write("huge.map", "type octile\nheight 65536\nwidth 65536\nmap\n");
  dir.write("wide.map", "type octile\nheight 10\nwidth 1000000000\nmap\n");
  dir.write("bad-profile.yaml", "profile:\n  a: one\n  b: 3\n  tau_pt: 0.5\n");
}

}  // namespace

TEST_CASE("a bad grid scenario is one located line and status 2 from run, step, plan and path") {
  const ScratchDir dir;
  write_side_files(dir);
  const char* env = std::getenv("COURIER_SANITIZED");
  const bool sanitized = env != nullptr && std::string(env) == "1";
  int i = 0;
  for (const BadScenario& c : kBadScenarios) {
    const std::string name = c.name;
    CAPTURE(name);
    const std::string file = dir.write("case" + std::to_string(i++) + ".yaml", c.yaml);
    const std::string where = std::string(c.where).find(".map") != std::string::npos ||
                                      std::string(c.where).find("/dev/") == 0 ||
                                      std::string(c.where).find(".yaml") != std::string::npos
                                  ? c.where
                                  : file + c.where;
    // Each through run and, in turn, one of the other three (one loader, four
    // callers); under the sanitizers (slow process start) through one of the four.
    const int k = sanitized ? i % 4 : 1 + i % 3;
    if (!sanitized || k == 0) expect_error({"run", file}, where, c.what);
    if (k == 1) expect_error({"step", file}, where, c.what);
    if (k == 2) expect_error({"plan", file}, where, c.what);
    if (k == 3) expect_error({"path", file, "--from", "0,0", "--to", "1,0"}, where, c.what);
  }
}

TEST_CASE("a map that cannot be read names the scenario's line of `map` and the map") {
  const ScratchDir dir;
  const std::string file =
      dir.write("lost.yaml", "name: lost\nworld:\n  map: maps/gone.map\ndeliveries: 2\n");
  const std::string map = dir.str() + "/maps/gone.map";
  // One loader for every command that builds the world or calibrates on it.
  expect_error({"run", file}, file + ":3:8: world.map: " + map, "no such map file");
  expect_error({"path", file, "--from", "0,0", "--to", "1,0"}, file + ":3:8: world.map: " + map,
               "no such map file");
  expect_error({"calibrate", "--scenario", file}, file + ":3:8: world.map: " + map,
               "no such map file");
  const std::string folder = dir.write("folder.yaml", "world: {map: .}\ndeliveries: 2\n");
  expect_error({"run", folder}, folder + ":1:14: world.map: ", "is a directory");
}

TEST_CASE("a file that cannot be read is one line naming it and status 2") {
  const ScratchDir dir;
  SUBCASE("missing") {
    const std::string missing = dir.str() + "/no-such.yaml";
    expect_error({"run", missing}, missing);
    expect_error({"step", missing}, missing);
    expect_error({"plan", missing}, missing);
    expect_error({"path", dir.str() + "/no-such.map", "--from", "0,0", "--to", "1,1"},
                 "no-such.map", "no such map file");
    expect_error({"tour", dir.str() + "/no-such.tsp"}, "no-such.tsp");
  }
  SUBCASE("a directory") {
    expect_error({"run", dir.str()}, dir.str(), "directory");
    expect_error({"plan", dir.str()}, dir.str(), "directory");
    const std::string map_dir = dir.str() + "/maps.map";
    fs::create_directory(map_dir);
    expect_error({"path", map_dir, "--from", "0,0", "--to", "1,1"}, map_dir, "directory");
  }
  SUBCASE("empty") {
    const std::string empty = dir.write("empty.yaml", "");
    expect_error({"run", empty}, empty, "mapping");
    const std::string empty_map = dir.write("empty.map", "");
    expect_error({"path", empty_map, "--from", "0,0", "--to", "1,1"}, empty_map + ":1:", "empty");
  }
  SUBCASE("a device") {
    expect_error({"run", "/dev/zero"}, "/dev/zero", "is a device");
    expect_error({"plan", "/dev/null"}, "/dev/null", "is a device");
    // Every reader goes through tools/io: TSPLIB files and step scripts too.
    expect_error({"tour", "/dev/zero"}, "/dev/zero", "is a device");
    expect_error({"path", "/dev/zero", "--from", "0,0", "--to", "1,1"}, "/dev/zero", "is a device");
  }
  SUBCASE("unreadable (chmod 000)") {
    const std::string locked =
        dir.write("locked.yaml", "world: {width: 8, height: 8}\ndeliveries: 2\n");
    fs::permissions(locked, fs::perms::none);
    // Root reads anything: as root this runs as nobody, who must be able to
    // run the binary (a build tree that others can read and search).
    const Run probe = run_courier({"--version"}, /*unprivileged=*/true);
    const std::string why = "cannot run " COURIER_BINARY " as nobody (uid 65534): status " +
                            std::to_string(probe.status) +
                            "; make the build tree readable by others";
    REQUIRE_MESSAGE(probe.status == 0, why);
    expect_error({"run", locked}, locked, "Permission denied", /*unprivileged=*/true);
    const std::string locked_map = dir.write("locked.map", kWalledMap);
    fs::permissions(locked_map, fs::perms::none);
    expect_error({"path", locked_map, "--from", "0,0", "--to", "1,1"}, locked_map,
                 "Permission denied", /*unprivileged=*/true);
  }
}

TEST_CASE("a bad abstract scenario is one located line and status 2 from plan") {
  const ScratchDir dir;
  auto plan_fails = [&](const std::string& yaml, const std::string& where,
                        const std::string& what) {
    const std::string file = dir.write("abstract.yaml", yaml);
    expect_error({"plan", file}, file + where, what);
  };
  const std::string profile = "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n";
  plan_fails(profile + "legs: []\n", ":2:7:", "at least one leg");
  plan_fails(profile + "legs: [1, x]\n", ":2:11:", "expected a number");
  plan_fails(profile + "legs: 3\n", ":2:7:", "expected a list");
  plan_fails(profile + "legs: [1]\nrobot: {speed: 1}\n", ":3:", "no 'robot'");
  plan_fails(profile + "legs: [1]\nworld: {width: 8, height: 8}\n", ":1:", "either 'world'");
  plan_fails("profile: {speed: 0, a: 1.0, b: 3.0, tau_pt: 0.5}\nlegs: [1]\n", ":1:", "speed");
  plan_fails("tour_profile: {optimal_length: -1, lambda: 0.3, exchange_time: 0.2}\n" + profile +
                 "legs: [1]\n",
             ":1:", "");
  // Abstract scenarios cannot be run or stepped: they have no world.
  const std::string file = dir.write("ok.yaml", profile + "legs: [1, 2]\n");
  expect_error({"run", file}, file, "");
  expect_error({"path", file, "--from", "0,0", "--to", "1,1"}, file, "no world");
}

TEST_CASE("a bad command line is one line naming the option or argument and status 2") {
  const ScratchDir dir;
  SUBCASE("no subcommand, an unknown one, an unknown option") {
    // No subcommand: the list of them, one a line (cli_test), status 2.
    const Run bare = run_courier({});
    CHECK(bare.status == 2);
    CHECK(bare.err.rfind("courier: a subcommand is required, one of:\n  run ", 0) == 0);
    CHECK(bare.out.empty());
    expect_error({"frobnicate"}, "unknown subcommand 'frobnicate'");
    expect_error({"--frobnicate"}, "--frobnicate");
    for (const char* sub : {"run", "step", "plan"})
      expect_error({sub, kDefault, "--no-such-option"}, "--no-such-option");
    expect_error({"path", kMap, "--from", "0,0", "--to", "1,1", "--no-such-option"},
                 "--no-such-option");
    expect_error({"tour", kTsp, "--no-such-option"}, "--no-such-option");
    expect_error({"calibrate", "--no-such-option"}, "--no-such-option");
    expect_error({"run", kDefault, "extra-argument"}, "extra-argument");
  }
  SUBCASE("a missing required argument") {
    expect_error({"run"}, "scenario is required");
    expect_error({"step"}, "scenario is required");
    expect_error({"plan"}, "scenario is required");
    expect_error({"tour"}, "file is required");
    expect_error({"path", kMap, "--from", "0,0"}, "--to is required");
    expect_error({"path", kMap, "--to", "0,0"}, "--from is required");
    expect_error({"path", "--from", "0,0", "--to", "1,1"}, "world is required");
    expect_error({"run", kDefault, "--seed"}, "--seed");
  }
  SUBCASE("bad --seed values, for every subcommand that takes one") {
    for (const char* value : {"abc", "-1", "1.5", "99999999999999999999999", ""}) {
      CAPTURE(value);
      expect_error({"run", kDefault, "--seed", value}, "--seed");
      expect_error({"step", kDefault, "--seed", value}, "--seed");
      expect_error({"tour", kTsp, "--seed", value}, "--seed");
      expect_error({"calibrate", "--seed", value}, "--seed");
    }
  }
  SUBCASE("run and step: bad --scheduler, an unwritable --trace") {
    expect_error({"run", kDefault, "--scheduler", "pr9"}, "--scheduler");
    expect_error({"step", kDefault, "--scheduler", "fastest"}, "--scheduler");
    const std::string trace = dir.str() + "/no-such-dir/trace.jsonl";
    expect_error({"run", kDefault, "--trace", trace}, trace, "cannot write");
    expect_error({"step", kDefault, "--commands", dir.str() + "/no-such-commands"},
                 "no-such-commands");
  }
  SUBCASE("plan: a bad --width") {
    expect_error({"plan", kDefault, "--width", "5"}, "--width");
    expect_error({"plan", kDefault, "--width", "wide"}, "--width");
  }
  SUBCASE("path: bad cells and options") {
    expect_error({"path", kMap, "--from", "a,b", "--to", "1,1"}, "--from");
    expect_error({"path", kMap, "--from", "0,0", "--to", "3;4"}, "--to");
    expect_error({"path", kMap, "--from", "0,0", "--to", "32,0"}, "--to", "off the 32 x 32 map");
    expect_error({"path", kMap, "--from", "-1,0", "--to", "1,1"}, "--from", "off the");
    expect_error({"path", kMap, "--from", "0,0", "--to", "1,1", "--expansions", "-1"},
                 "--expansions");
    expect_error({"path", kMap, "--from", "0,0", "--to", "1,1", "--expansions", "many"},
                 "--expansions");
    expect_error({"path", kMap, "--from", "0,0", "--to", "1,1", "--ties", "random"}, "--ties");
    const std::string walled = dir.write("walled.map", kWalledMap);
    expect_error({"path", walled, "--from", "2,0", "--to", "0,0"}, "--from", "blocked");
    expect_error({"path", walled, "--from", "0,0", "--to", "4,2"}, walled, "unreachable");
  }
  SUBCASE("tour: bad --method, malformed files") {
    expect_error({"tour", kTsp, "--method", "annealing"}, "--method");
    const std::string bad = dir.write("bad.tsp", "NAME: bad\nTYPE: TSP\nDIMENSION: x\n");
    expect_error({"tour", bad}, bad + ":3");
  }
  SUBCASE("calibrate: bad option values") {
    expect_error({"calibrate", "--width", "1"}, "--width");
    expect_error({"calibrate", "--width", "wide"}, "--width");
    expect_error({"calibrate", "--height", "-4"}, "--height");
    expect_error({"calibrate", "--density", "1.5"}, "--density");
    expect_error({"calibrate", "--density", "-0.1"}, "--density");
    expect_error({"calibrate", "--speed", "0"}, "--speed");
    expect_error({"calibrate", "--speed", "-1"}, "--speed");
    expect_error({"calibrate", "--expansion-cost", "-0.3"}, "--expansion-cost");
    expect_error({"calibrate", "--legs", "0"}, "--legs");
    expect_error({"calibrate", "--tour-trials", "0"}, "--tour-trials");
    expect_error({"calibrate", "--min-locations", "2"}, "--min-locations");
    expect_error({"calibrate", "--min-locations", "10", "--max-locations", "5"}, "--min-locations");
    expect_error({"calibrate", "--tour-distance", "euclid"}, "--tour-distance");
    // Landmark tours need a table.
    expect_error({"calibrate", "--tour-distance", "landmark"}, "--tour-distance",
                 "give --landmarks K");
    expect_error({"calibrate", "--tour-distance", "landmark", "--landmarks", "0"},
                 "--tour-distance", "give --landmarks K");
  }
}

TEST_CASE("a message with a multi-line value in it still takes one line") {
  const ScratchDir dir;
  const std::string file =
      dir.write("multiline.yaml", "world: {width: \"8\\n9\", height: 8}\ndeliveries: 2\n");
  expect_error({"run", file}, file + ":1:16:", "'8\\n9'");
}

TEST_CASE("a key given twice is one line naming the second occurrence and status 2") {
  const ScratchDir dir;
  const std::string top =
      dir.write("top.yaml", "seed: 1\nseed: 2\nworld: {width: 8, height: 8}\ndeliveries: 2\n");
  expect_error({"run", top}, top + ":2:1:", "key 'seed' given twice (first at line 1");
  expect_error({"plan", top}, top + ":2:1:", "key 'seed' given twice");
  const std::string flow = dir.write("flow.yaml", "world: {width: 8, width: 9}\ndeliveries: 2\n");
  expect_error({"run", flow}, flow + ":1:19:", "world: key 'width' given twice");
  const std::string block =
      dir.write("block.yaml", "world:\n  width: 8\n  height: 8\n  height: 9\ndeliveries: 2\n");
  expect_error({"step", block},
               block + ":4:3:", "world: key 'height' given twice (first at line 3");
  // Deeper, in a list element, and a quoted spelling of the same key.
  const std::string deep =
      dir.write("deep.yaml",
                "world: {width: 8, height: 8}\ndeliveries: 2\nprofile:\n  breakpoints: [[0, 2]]\n"
                "  'breakpoints': [[0, 3]]\n");
  expect_error({"run", deep}, deep + ":5:3:", "profile: key 'breakpoints' given twice");
  // An abstract scenario, and a profile file it names.
  const std::string abstract =
      dir.write("abstract.yaml",
                "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5, a: 2.0}\nlegs: [1, 2]\n");
  expect_error({"plan", abstract}, abstract + ":1:52:", "key 'a' given twice");
  const std::string profile = dir.write(
      "profile.yaml", "profile:\n  a: 1.0\n  b: 3.0\n  tau_pt: 0.5\n  speed: 1.0\n  b: 4.0\n");
  const std::string uses =
      dir.write("uses.yaml", "profile: {file: " + profile + "}\nlegs: [1, 2]\n");
  expect_error({"plan", uses}, profile + ":6:3:", "profile: key 'b' given twice");
}

TEST_CASE("a second YAML document is one line naming its line and status 2") {
  const ScratchDir dir;
  const std::string two =
      dir.write("two.yaml", "world: {width: 8, height: 8}\ndeliveries: 2\n---\nseed: 2\n");
  expect_error({"run", two}, two + ":3:1:", "second YAML document");
  expect_error({"plan", two}, two + ":3:1:", "second YAML document");
  // A trailing separator with nothing after it is a second, empty document: refused too.
  const std::string trailing =
      dir.write("trailing.yaml", "world: {width: 8, height: 8}\ndeliveries: 2\n\n---\n");
  expect_error({"run", trailing}, trailing + ":4:1:", "second YAML document");
  // A leading `---` and a closing `...` are one document.
  const std::string framed =
      dir.write("framed.yaml", "---\nworld: {width: 8, height: 8}\ndeliveries: 2\n...\n");
  const Run ok = run_courier({"plan", framed});
  CAPTURE(ok.err);
  CHECK(ok.status == 0);
  CHECK(without_notes(ok.err).empty());
}

TEST_CASE("a figure that overflows is one line naming the scenario and status 2, never printed") {
  const ScratchDir dir;
  const std::string profile = "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n";
  for (const char* scheduler : {"none", "pr1", "plan-first", "greedy"}) {
    CAPTURE(scheduler);
    const std::string file =
        dir.write(std::string(scheduler) + ".yaml", std::string("scheduler: ") + scheduler + "\n" +
                                                        profile + "legs: [1e308, 1e308]\n");
    expect_error({"plan", file}, file + ": ", "not finite");
    expect_error({"plan", file, "--json"}, file + ": ", "not finite");
  }
  const std::string slow = dir.write(
      "slow.yaml", "profile: {speed: 1e-300, a: 1.0, b: 3.0, tau_pt: 0.5}\nlegs: [1e10, 1e10]\n");
  expect_error({"plan", slow, "--json"}, slow + ": ", "not finite");
  // Grid scenarios: the default profile scales with the speed and the expansion cost.
  const std::string crawl = dir.write(
      "crawl.yaml", "world: {width: 8, height: 8}\nrobot: {speed: 1e-308}\ndeliveries: 2\n");
  expect_error({"run", crawl}, crawl + ": ", "magnitudes");
  expect_error({"plan", crawl, "--json"}, crawl + ": ", "magnitudes");
  const std::string costly =
      dir.write("costly.yaml",
                "world: {width: 8, height: 8}\nplanning: {expansion_cost: 1e308}\ndeliveries: 2\n");
  expect_error({"run", costly, "--json"}, costly + ": ", "magnitudes");
}

// Unit level, in-process: the kind and location of the errors above, and the
// JSON check itself. (Included here so that this block can be appended whole.)
#include <limits>

#include "sim/input_error.hpp"
#include "tools/io/json.hpp"
#include "tools/scenario/yaml_reader.hpp"
namespace {

courier::InputError parse_error(const std::string& text) {
  try {
    courier::YamlReader::parse(text, "in.yaml");
  } catch (const courier::InputError& e) {
    return e;
  }
  FAIL("no InputError for: " << text);
  return courier::InputError("", 0, 0, "");
}

}  // namespace

TEST_CASE("YamlReader::parse refuses repeated keys and second documents as syntax errors") {
  using Kind = courier::InputError::Kind;
  const courier::InputError top = parse_error("seed: 1\nseed: 2\n");
  CHECK(top.kind() == Kind::syntax);
  CHECK(top.line() == 2);
  CHECK(top.column() == 1);
  CHECK(std::string(top.what()) ==
        "in.yaml:2:1: key 'seed' given twice (first at line 1, column 1)");
  const courier::InputError nested = parse_error("a:\n  - {b: 1}\n  - {c: {d: 1, d: 2}}\n");
  CHECK(nested.kind() == Kind::syntax);
  CHECK(std::string(nested.what()).find("in.yaml:3:16: a[1].c: key 'd' given twice") == 0);
  const courier::InputError doc = parse_error("seed: 1\n---\nseed: 2\n");
  CHECK(doc.kind() == Kind::syntax);
  CHECK(doc.line() == 2);
  CHECK(parse_error("seed: 1\n--- \n").line() == 2);
  CHECK(parse_error("a: [1, 2\n").kind() == Kind::syntax);
  // Not repeats: the same key in sibling mappings, a key equal to a value, aliases.
  CHECK_NOTHROW(courier::YamlReader::parse("a: {x: 1}\nb: {x: 1}\nx: x\n", "in.yaml"));
  CHECK_NOTHROW(courier::YamlReader::parse("a: &p {x: 1}\nb: *p\nc: [*p, *p]\n", "in.yaml"));
  CHECK_NOTHROW(courier::YamlReader::parse("---\na: 1\n...\n", "in.yaml"));
  CHECK_NOTHROW(courier::YamlReader::parse("", "in.yaml"));
  // A self-referencing alias does not send a walk round in circles.
  CHECK_NOTHROW(courier::YamlReader::parse("a: &x [1, *x]\n", "in.yaml"));
}

TEST_CASE("dump_checked refuses a non-finite number, naming the input and the key") {
  const double inf = std::numeric_limits<double>::infinity();
  const courier::Json j{{"legs", courier::Json::array({courier::Json{{"end", inf}}})}};
  try {
    (void)courier::dump_checked(j, "in.yaml");
    FAIL("no InputError");
  } catch (const courier::InputError& e) {
    CHECK(e.kind() == courier::InputError::Kind::value);
    CHECK(std::string(e.what()).find("in.yaml: ") == 0);
    CHECK(std::string(e.what()).find("end") != std::string::npos);
  }
  CHECK(courier::dump_checked(courier::Json{{"x", 1.5}}, "in.yaml") == "{\"x\":1.5}");
}

TEST_CASE("an output path that cannot be written is refused before any work, naming the option") {
  const ScratchDir dir;
  const std::string folder = dir.str();
  const std::string missing = dir.str() + "/no-such-dir/out";
  const std::string file = dir.write("file.txt", "x");
  const std::vector<std::string> quick{"--trials", "2", "--schedulers", "none", "--threads", "1"};
  auto compare = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"compare", kDefault};
    args.insert(args.end(), quick.begin(), quick.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  // Nothing on stdout: the report, printed before any file is written, never came.
  expect_error(compare({"--csv", folder}), "--csv", "is a folder");
  expect_error(compare({"--csv", missing + ".csv"}), "--csv", "does not exist");
  expect_error(compare({"--plots", file}), "--plots", "not a folder");
  // A folder nobody may write to, its owner included.
  const std::string read_only = dir.str() + "/read-only";
  fs::create_directory(read_only);
  fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                 fs::perms::group_exec | fs::perms::others_read |
                                 fs::perms::others_exec);
  expect_error(compare({"--csv", read_only + "/trials.csv"}), "--csv", "not writable",
               /*unprivileged=*/true);
  expect_error({"run", kDefault, "--trace", folder}, "--trace", "is a folder");
  expect_error({"world", kDefault, "--out", missing + ".map"}, "--out", "does not exist");
  expect_error({"calibrate", "--legs", "100", "--out", folder}, "--out", "is a folder");
  expect_error({"calibrate", "--legs", "100", "--plots", file}, "--plots", "not a folder");
  CHECK(!fs::exists(read_only + "/trials.csv.partial"));
}

TEST_CASE("a bad COURIER_LOG_LEVEL or --log-level is one line and status 2") {
  expect_error({"--log-level", "loud", "run", kDefault}, "--log-level", "unknown log level 'loud'");
  expect_error({"run", kDefault, "--log-level"}, "--log-level");
  ::setenv("COURIER_LOG_LEVEL", "chatty", 1);
  expect_error({"run", kDefault}, "COURIER_LOG_LEVEL", "unknown log level 'chatty'");
  ::unsetenv("COURIER_LOG_LEVEL");
}

// ---- deliveries from a Moving AI .scen (tools/scenario/scen_file.hpp) ----

TEST_CASE(
    "deliveries from a .scen: a missing file, another map, rows past its end, a blocked or "
    "mis-sized cell are one line naming the scenario's and the .scen's lines") {
  const ScratchDir dir;
  dir.write("small.map", "type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n");
  // Row 0 is fine; row 1's goal (1, 1) is blocked; row 2 is of another map;
  // row 3 claims a 5 x 3 map. A blank line before row 3: lines are not rows.
  const std::string scen = dir.write("small.map.scen",
                                     "version 1\n"
                                     "0\tsmall.map\t4\t3\t0\t0\t3\t2\t5\n"
                                     "0\tsmall.map\t4\t3\t0\t0\t1\t1\t2\n"
                                     "0\tother.map\t4\t3\t0\t0\t2\t0\t2\n"
                                     "\n"
                                     "0\tsmall.map\t5\t3\t0\t0\t2\t0\t2\n");
  auto scenario = [&](const std::string& name, const std::string& deliveries,
                      const std::string& more = "") {
    return dir.write(name, "world: {map: small.map}\n" + more + "deliveries: " + deliveries + "\n");
  };
  const std::string gone = scenario("gone.yaml", "{scen: gone.scen, count: 1}");
  expect_error({"run", gone}, gone + ":2:20: deliveries.scen: " + dir.str() + "/gone.scen",
               "no such scen file");
  const std::string other = scenario("other.yaml", "{scen: small.map.scen, first: 2, count: 1}");
  expect_error({"run", other},
               other + ":2:20: deliveries: " + scen + ":4 is a problem on other.map",
               "but the world's map is small.map");
  const std::string past = scenario("past.yaml", "{scen: small.map.scen, first: 3, count: 2}");
  expect_error({"run", past}, past + ":2:20: deliveries: rows 3..4 of " + scen,
               "it has 4 rows (0..3)");
  const std::string blocked = scenario("blocked.yaml", "{scen: small.map.scen, count: 2}");
  expect_error({"run", blocked}, blocked + ":2:20: delivery (1, 1) from " + scen + ":3 (its goal)",
               "is a blocked cell");
  const std::string sized = scenario("sized.yaml", "{scen: small.map.scen, first: 3, count: 1}");
  expect_error({"run", sized}, sized + ":2:20: deliveries: " + scen + ":6 is for a 5 x 3 map",
               "the world's is 4 x 3");
  const std::string random =
      dir.write("random.yaml",
                "world: {width: 4, height: 3}\ndeliveries: {scen: small.map.scen, count: 1}\n");
  expect_error({"run", random}, random + ":2:13:", "need a map world");
  const std::string started =
      scenario("started.yaml", "{scen: small.map.scen, count: 1}", "robot: {start: [0, 2]}\n");
  expect_error({"run", started}, started + ":3:13:", "gives the start too");
  const std::string typo = scenario("typo.yaml", "{scen: small.map.scen, cuont: 1}");
  expect_error({"run", typo}, typo + ":2:", "cuont");
  const std::string twice = scenario("twice.yaml", "{scen: small.map.scen, count: 1}");
  dir.write("small.map.scen", "version 1\n0\tsmall.map\t4\t3\t0\t0\t0\t0\t0\n");
  expect_error({"run", twice}, twice + ":2:20: delivery (0, 0) from " + scen + ":2 (its goal)",
               "is given twice (first at " + scen + ":2");
  dir.write("walled.map", "type octile\nheight 3\nwidth 4\nmap\n..@.\n..@.\n..@.\n");
  dir.write("walled.map.scen", "version 1\n0\twalled.map\t4\t3\t0\t0\t3\t1\t0\n");
  const std::string cut = dir.write(
      "cut.yaml", "world: {map: walled.map}\ndeliveries: {scen: walled.map.scen, count: 1}\n");
  expect_error({"run", cut},
               cut + ":2:20: delivery (3, 1) from " + dir.str() + "/walled.map.scen:2",
               "cannot be reached from the start");
}
