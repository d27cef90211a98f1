// The command line as users meet it: exit statuses, messages naming the file
// and line, and outputs that parse. Driven in-process through courier_main,
// plus a few runs of the real binary for the process exit status.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"
#include "scheduling/scheduler.hpp"
#include "tools/cli/app.hpp"
#include "tools/scenario/tsplib.hpp"

namespace {

using courier::testing::read_file;
using courier::testing::Result;
using courier::testing::run_courier;

// A scratch file in a folder of its own, removed with it.
struct TempFile {
  courier::testing::ScratchDir dir{"courier_cli_test"};
  std::filesystem::path path;
  explicit TempFile(const std::string& text, const std::string& name = "scenario.yaml")
      : path(dir.write(name, text)) {}
  std::string str() const { return path.string(); }
};

const std::string kDefault = std::string(COURIER_SOURCE_DIR) + "/scenarios/default.yaml";

}  // namespace

TEST_CASE("run on the default scenario simulates every leg after its deliberation") {
  const Result r = run_courier({"run", kDefault, "--json"});
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["scheduler"] == "pr1");
  CHECK(j["simulation"]["violations"].empty());
  const auto& legs = j["simulation"]["legs"];
  REQUIRE(legs.size() == 12);
  double previous_end = 0;
  for (const auto& leg : legs) {
    CHECK(leg["begin"].get<double>() >= previous_end);
    CHECK(leg["end"].get<double>() > leg["begin"].get<double>());
    // Every move is one cell, so the robot makes at least d of them.
    CHECK(leg["planned_cells"].get<int>() + leg["fallback_cells"].get<int>() >=
          leg["distance"].get<int>());
    previous_end = leg["end"].get<double>();
  }
  CHECK(j["simulated_completion"].get<double>() == doctest::Approx(previous_end));
  CHECK(j["predicted_completion"].get<double>() > 0);
}

TEST_CASE("every scheduler runs on the default scenario") {
  for (const char* scheduler : {"none", "plan-first", "greedy", "pr1"}) {
    CAPTURE(scheduler);
    const Result r = run_courier({"run", kDefault, "--json", "--scheduler", scheduler});
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["scheduler"] == scheduler);
    CHECK(j["simulation"]["violations"].empty());
    for (const auto& leg : j["simulation"]["legs"]) {
      if (std::string(scheduler) == "none") CHECK(leg["expansions"] == 0);
      if (std::string(scheduler) != "none" && std::string(scheduler) != "pr1")
        CHECK(leg["path_complete"] == true);
    }
  }
}

TEST_CASE("courier schedulers lists the scheduler table, with each row's closed-loop twin") {
  const Result r = run_courier({"schedulers", "--json"});
  REQUIRE(r.status == 0);
  const auto rows = nlohmann::json::parse(r.out);
  const auto table = courier::scheduling::schedulers();
  REQUIRE(rows.size() == table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto& t = table[i];
    const auto& row = rows[i];
    CAPTURE(t.name);
    CHECK(row["name"] == std::string(t.name));
    CHECK(row["help"] == std::string(t.help));
    CHECK(row["closed_loop"] == t.closed_loop());
    CHECK(row["improves_tour"] == t.needs_tour_profile);
    CHECK(row["baseline"] == t.baseline);
    if (t.closed_loop())
      CHECK(row["closed_loop_of"] ==
            std::string(courier::scheduling::traits(*t.closed_loop_of).name));
    else
      CHECK(row["closed_loop_of"].is_null());
  }
  // Known rows, independently of the table: pr1-dp monitors pr1 by DP.
  const auto dp = std::find_if(rows.begin(), rows.end(),
                               [](const auto& row) { return row["name"] == "pr1-dp"; });
  REQUIRE(dp != rows.end());
  CHECK((*dp)["closed_loop_of"] == "pr1");
  CHECK((*dp)["monitor"] == "dp");
  CHECK((*dp)["kind"] == "monitored closed loop");
  // The text form: a line per row, its name first.
  const Result text = run_courier({"schedulers"});
  REQUIRE(text.status == 0);
  CHECK(std::count(text.out.begin(), text.out.end(), '\n') ==
        static_cast<std::ptrdiff_t>(table.size()));
  CHECK(text.out.rfind("none ", 0) == 0);
}

TEST_CASE("the same scenario and seed give the same output byte for byte") {
  const Result a = run_courier({"run", kDefault});
  const Result b = run_courier({"run", kDefault});
  REQUIRE(a.status == 0);
  CHECK(a.out == b.out);
  const Result c = run_courier({"run", kDefault, "--seed", "2"});
  CHECK(c.out != a.out);
}

TEST_CASE("bad input exits with status 2 and names the file and line") {
  SUBCASE("a missing file") {
    const Result r = run_courier({"run", "/no/such/file.yaml"});
    CHECK(r.status == 2);
    CHECK(r.err.find("/no/such/file.yaml") != std::string::npos);
  }
  SUBCASE("an unknown key") {
    TempFile f("seed: 1\nworld:\n  width: 8\n  height: 8\n  obstacle_densty: 0.2\ndeliveries: 2\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find(f.str() + ":5:3:") != std::string::npos);
    CHECK(r.err.find("obstacle_densty") != std::string::npos);
  }
  SUBCASE("a density outside [0, 1)") {
    TempFile f("world: {width: 8, height: 8, obstacle_density: 1.5}\ndeliveries: 2\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find(":1:") != std::string::npos);
  }
  SUBCASE("a negative size") {
    TempFile f("world: {width: -8, height: 8}\ndeliveries: 2\n");
    CHECK(run_courier({"run", f.str()}).status == 2);
  }
  SUBCASE("a huge world") {
    TempFile f("world: {width: 65536, height: 65536}\ndeliveries: 2\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find("too large") != std::string::npos);
  }
  SUBCASE("a start on a blocked cell") {
    TempFile map("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n", "tiny.map");
    TempFile f("world: {map: " + map.str() + "}\nrobot:\n  start: [1, 0]\ndeliveries: [[0, 1]]\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find(":3:10:") != std::string::npos);
    CHECK(r.err.find("blocked") != std::string::npos);
  }
  SUBCASE("an unreachable delivery") {
    TempFile map("type octile\nheight 1\nwidth 3\nmap\n.@.\n", "wall.map");
    TempFile f("world: {map: " + map.str() + "}\nrobot: {start: [0, 0]}\ndeliveries: [[2, 0]]\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot be reached") != std::string::npos);
  }
  SUBCASE("more deliveries than free cells") {
    TempFile f("world: {width: 3, height: 3, obstacle_density: 0.0}\ndeliveries: 9\n");
    CHECK(run_courier({"run", f.str()}).status == 2);
  }
  SUBCASE("malformed YAML") {
    TempFile f("world: [unclosed\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find(f.str() + ":") != std::string::npos);
  }
  SUBCASE("a wrong type") {
    TempFile f("seed: abc\nworld: {width: 8, height: 8}\ndeliveries: 2\n");
    const Result r = run_courier({"run", f.str()});
    CHECK(r.status == 2);
    CHECK(r.err.find(":1:7:") != std::string::npos);
  }
}

TEST_CASE("usage errors exit with status 2 and help with 0") {
  CHECK(run_courier({}).status == 2);
  CHECK(run_courier({"frobnicate"}).status == 2);
  CHECK(run_courier({"run", kDefault, "--no-such-option"}).status == 2);
  CHECK(run_courier({"run"}).status == 2);
  const Result help = run_courier({"run", "--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("--json") != std::string::npos);
}

TEST_CASE("the installed binary returns the statuses as process exit codes") {
  const std::string bin = COURIER_BINARY;
  auto status = [&](const std::string& args) {
    const int raw = std::system((bin + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  CHECK(status("run " + kDefault) == 0);
  CHECK(status("run /no/such/file.yaml") == 2);
  CHECK(status("--help") == 0);
  CHECK(status("nonsense") == 2);
}

TEST_CASE("path prints an optimal path as JSON and a partial one when interrupted") {
  const std::string map = std::string(COURIER_DATA_DIR) + "/movingai/mapf/random-32-32-20.map";
  const Result full = run_courier({"path", map, "--from", "0,0", "--to", "31,31", "--json"});
  REQUIRE(full.status == 0);
  const auto j = nlohmann::json::parse(full.out);
  CHECK(j["complete"] == true);
  CHECK(j["length"].get<std::size_t>() + 1 == j["path"].size());
  CHECK(j["path"].front() == nlohmann::json::array({0, 0}));
  CHECK(j["path"].back() == nlohmann::json::array({31, 31}));
  CHECK(j["length"].get<int>() >= 62);  // at least the Manhattan distance

  const Result part =
      run_courier({"path", map, "--from", "0,0", "--to", "31,31", "--expansions", "20", "--json"});
  REQUIRE(part.status == 0);
  const auto p = nlohmann::json::parse(part.out);
  CHECK(p["complete"] == false);
  CHECK(p["expansions"] == 20);
  REQUIRE(!p["path"].empty());
  CHECK(p["path"].front() == nlohmann::json::array({0, 0}));
  for (std::size_t i = 1; i < p["path"].size(); ++i) {
    const int dx = std::abs(p["path"][i][0].get<int>() - p["path"][i - 1][0].get<int>());
    const int dy = std::abs(p["path"][i][1].get<int>() - p["path"][i - 1][1].get<int>());
    CHECK(dx + dy == 1);
  }

  const Result text = run_courier({"path", map, "--from", "0,0", "--to", "31,31"});
  CHECK(text.status == 0);
  CHECK(text.out.find("complete path") != std::string::npos);
  CHECK(text.out.find('G') != std::string::npos);
}

TEST_CASE("path rejects cells off the map, blocked cells, bad syntax and unreachable goals") {
  const std::string map = std::string(COURIER_DATA_DIR) + "/movingai/mapf/random-32-32-20.map";
  CHECK(run_courier({"path", map, "--from", "0,0", "--to", "32,0"}).status == 2);
  CHECK(run_courier({"path", map, "--from", "0,0", "--to", "-1,0"}).status == 2);
  CHECK(run_courier({"path", map, "--from", "0,0", "--to", "3;4"}).status == 2);
  CHECK(run_courier({"path", map, "--from", "0,0"}).status == 2);
  TempFile walled("type octile\nheight 3\nwidth 3\nmap\n.@.\n@@.\n...\n", "walled.map");
  const Result unreachable = run_courier({"path", walled.str(), "--from", "0,0", "--to", "2,2"});
  CHECK(unreachable.status == 2);
  CHECK(unreachable.err.find("unreachable") != std::string::npos);
  const Result blocked = run_courier({"path", walled.str(), "--from", "1,0", "--to", "2,2"});
  CHECK(blocked.status == 2);
  CHECK(blocked.err.find("blocked") != std::string::npos);
}

TEST_CASE("tour prints closed tours whose TSPLIB length is what it reports") {
  const std::string data = std::string(COURIER_DATA_DIR) + "/tsplib/";
  auto measured = [](const courier::TsplibInstance& inst, const nlohmann::json& tour) {
    std::int64_t length = 0;
    const int n = static_cast<int>(tour.size());
    for (int i = 0; i < n; ++i) length += inst.distance(tour[i], tour[(i + 1) % n]);
    return length;
  };
  struct Case {
    const char* name;
    std::int64_t optimum;
  };
  for (const Case c : {Case{"burma14", 3323}, Case{"ulysses16", 6859}, Case{"berlin52", 7542},
                       Case{"att48", 10628}}) {
    CAPTURE(c.name);
    const courier::TsplibInstance inst = courier::read_tsplib(data + c.name + ".tsp");
    for (const char* method : {"two-opt", "or-opt", "exact"}) {
      CAPTURE(method);
      const Result r = run_courier({"tour", data + c.name + ".tsp", "--method", method, "--json"});
      if (std::string(method) == "exact" && inst.size() > 16) {
        CHECK(r.status == 2);
        continue;
      }
      REQUIRE(r.status == 0);
      const auto j = nlohmann::json::parse(r.out);
      std::vector<int> sorted = j["tour"].get<std::vector<int>>();
      std::sort(sorted.begin(), sorted.end());
      for (int i = 0; i < inst.size(); ++i) CHECK(sorted[i] == i);  // a permutation of 0..n-1
      CHECK(j["length"].get<std::int64_t>() == measured(inst, j["tour"]));
      CHECK(j["length"].get<std::int64_t>() >= c.optimum);  // never below the published optimum
      if (std::string(method) == "exact") CHECK(j["length"].get<std::int64_t>() == c.optimum);
    }
  }
}

TEST_CASE("tour rejects missing and malformed files and unknown methods") {
  CHECK(run_courier({"tour", "/no/such.tsp"}).status == 2);
  TempFile bad(
      "NAME: bad\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 "
      "x 1\n",
      "bad.tsp");
  const Result r = run_courier({"tour", bad.str()});
  CHECK(r.status == 2);
  CHECK(r.err.find(bad.str() + ":7") != std::string::npos);
  const std::string burma = std::string(COURIER_DATA_DIR) + "/tsplib/burma14.tsp";
  CHECK(run_courier({"tour", burma, "--method", "simulated-annealing"}).status == 2);
}

TEST_CASE("plan reproduces docs/contracts.md's worked example exactly") {
  const std::string example = std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/abstract.yaml";
  const Result r = run_courier({"plan", example, "--json"});
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["scheduler"] == "pr1");
  CHECK(j["predicted_completion"].get<double>() == 26.0);
  CHECK(j["tour_improvement"]["time"].get<double>() == 0.0);
  const double want[3][4] = {{10, 5, 5, 15}, {4, 2, 15, 19}, {7, 3.5, 19, 26}};
  REQUIRE(j["legs"].size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(j["legs"][i]["distance"].get<double>() == want[i][0]);
    CHECK(j["legs"][i]["deliberation"].get<double>() == want[i][1]);
    CHECK(j["legs"][i]["begin"].get<double>() == want[i][2]);
    CHECK(j["legs"][i]["end"].get<double>() == want[i][3]);
  }
  const Result text = run_courier({"plan", example});
  CHECK(text.status == 0);
  CHECK(text.out.find("predicted completion 26") != std::string::npos);
  CHECK(text.out.find("leg 3 |") != std::string::npos);  // the Gantt chart
}

TEST_CASE("plan gives every scheduler a schedule for abstract and grid scenarios") {
  TempFile f(
      "scheduler: pr1\nprofile: {breakpoints: [[0, 2.9], [0.3, 2.0], [3, 1.1]]}\n"
      "legs: [10, 4, 7, 12, 9, 30]\n"
      "tour_profile: {optimal_length: 40.0, lambda: 0.25, exchange_time: 0.2}\n");
  for (const char* scheduler : {"none", "plan-first", "greedy", "pr1", "pr2", "pr3"}) {
    CAPTURE(scheduler);
    TempFile g(std::string(read_file(f.path)).replace(11, 3, scheduler));
    const Result r = run_courier({"plan", g.str(), "--json"});
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["scheduler"] == scheduler);
    CHECK(j["legs"].size() == 6);
  }
  CHECK(run_courier({"plan", kDefault, "--json"}).status == 0);
}

TEST_CASE("plan rejects bad abstract scenarios naming the file, line and key") {
  auto fails_at = [](const std::string& text, const std::string& where, const std::string& what) {
    TempFile f(text);
    const Result r = run_courier({"plan", f.str()});
    CHECK(r.status == 2);
    CHECK_MESSAGE(r.err.find(f.str() + where) != std::string::npos, r.err);
    CHECK_MESSAGE(r.err.find(what) != std::string::npos, r.err);
  };
  const std::string profile = "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n";
  fails_at("scheduler: pr1\nlegs: [10, 4]\n", ":", "profile");
  fails_at("scheduler: pr1\n" + profile + "legs: [10, -4]\n", ":3:", "non-negative");
  fails_at("scheduler: pr1\nprofile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0}\nlegs: [1]\n",
           ":2:", "tau_pt");
  fails_at("scheduler: pr7\n" + profile + "legs: [1]\n", ":1:12:", "unknown scheduler");
  fails_at("scheduler: pr2\n" + profile + "legs: [1, 2]\n", ":", "tour_profile");
  fails_at("scheduler: pr1\nprofile: {breakpoints: [[0, 2], [1, 1.5], [2, 0.5]]}\nlegs: [1]\n",
           ":2:", "convex");
  fails_at("scheduler: pr1\n" + profile + "legs: [1]\nlegz: [2]\n", ":4:1:", "unknown key");
}

// ---- Logging, CLI conventions (issue 14) ----

namespace {

const std::string kData = COURIER_DATA_DIR;

std::string fmt_percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f%%", 100 * fraction);
  return text;
}

std::size_t count_of(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("--log-level debug logs every kernel event on stderr and leaves --json's stdout as is") {
  const Result plain = run_courier({"run", kDefault, "--json"});
  REQUIRE(plain.status == 0);
  CHECK(plain.err.empty());  // warn, the default, has nothing to say about the default scenario
  const auto events = nlohmann::json::parse(plain.out)["simulation"]["events"].get<std::size_t>();
  for (const auto& args :
       {std::vector<std::string>{"--log-level", "debug", "run", kDefault, "--json"},
        std::vector<std::string>{"run", kDefault, "--json", "--log-level", "debug"}}) {
    const Result debug = run_courier(args);
    REQUIRE(debug.status == 0);
    CHECK(debug.out == plain.out);
    CHECK(count_of(debug.err, "courier: debug: event ") == events);
    CHECK(debug.err.find("courier: info: ") != std::string::npos);  // info is above debug
  }
  const Result off = run_courier({"run", kDefault, "--json", "--log-level", "off"});
  CHECK(off.out == plain.out);
  CHECK(off.err.empty());
}

TEST_CASE("COURIER_LOG_LEVEL chooses the level when --log-level is not given; bad levels exit 2") {
  ::setenv("COURIER_LOG_LEVEL", "debug", 1);
  const Result env = run_courier({"run", kDefault});
  const Result overridden = run_courier({"run", kDefault, "--log-level", "warn"});
  ::setenv("COURIER_LOG_LEVEL", "loud", 1);
  const Result bad_env = run_courier({"run", kDefault});
  ::unsetenv("COURIER_LOG_LEVEL");
  CHECK(env.status == 0);
  CHECK(env.err.find("courier: debug: event {\"event\":1,") != std::string::npos);
  CHECK(overridden.err.empty());
  CHECK(bad_env.status == 2);
  CHECK(bad_env.err.find("COURIER_LOG_LEVEL") != std::string::npos);
  const Result bad = run_courier({"run", kDefault, "--log-level", "verbose"});
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--log-level") != std::string::npos);
  CHECK(bad.err.find("trace, debug, info, warn, error, off") != std::string::npos);
}

TEST_CASE("calibrate warns on stderr below 2,000 legs, and --log-level error silences it") {
  const std::vector<std::string> small{"calibrate", "--legs",          "100", "--tour-trials",
                                       "2",         "--min-locations", "4",   "--max-locations",
                                       "5",         "--threads",       "1"};
  const Result r = run_courier(small);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("courier: warning: ") != std::string::npos);
  CHECK(r.err.find("--legs 100") != std::string::npos);
  CHECK(r.out.find("courier: warning") == std::string::npos);
  auto quiet_args = small;
  quiet_args.insert(quiet_args.begin(), {"--log-level", "error"});
  const Result quiet = run_courier(quiet_args);
  CHECK(quiet.status == 0);
  CHECK(quiet.err.find("warning") == std::string::npos);
  CHECK(quiet.out == r.out);
}

TEST_CASE("calibrate --tour-distance landmark measures the tours in landmark distance") {
  // A dense random world, where landmark tours differ from Manhattan ones:
  // the flag must reach the tour calibration, so the tour profile changes
  // while the path profile (the same legs, by d_L) does not.
  const courier::testing::ScratchDir dir{"courier_cli_test"};
  const std::vector<std::string> base{
      "--log-level", "error",           "calibrate", "--width",         "48",  "--height",
      "48",          "--density",       "0.35",      "--legs",          "200", "--tour-trials",
      "12",          "--min-locations", "8",         "--max-locations", "9",   "--landmarks",
      "8",           "--threads",       "1"};
  auto with = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), {"--out", dir.file(out).string()});
    args.insert(args.end(), extra.begin(), extra.end());
    REQUIRE(run_courier(args).status == 0);
    return std::string(read_file(dir.file(out)));
  };
  const std::string manhattan = with("m.yaml", {});
  const std::string landmark = with("l.yaml", {"--tour-distance", "landmark"});
  // A top-level key's block: from its line to the next top-level key.
  const auto section = [](const std::string& text, const std::string& key) {
    const std::size_t at = text.find("\n" + key + ":\n");
    REQUIRE(at != std::string::npos);
    std::size_t end = at + 1;
    do end = text.find('\n', end + 1);
    while (end != std::string::npos && end + 1 < text.size() &&
           (text[end + 1] == ' ' || text[end + 1] == '#'));
    return text.substr(at, end - at);
  };
  CHECK(section(manhattan, "profile") == section(landmark, "profile"));
  // The legs driven after 2-opt, and the tour model, are landmark 2-opt's.
  CHECK(section(manhattan, "improved_profile") != section(landmark, "improved_profile"));
  CHECK(section(manhattan, "tour_model") != section(landmark, "tour_model"));
}

TEST_CASE("every subcommand's --help shows the defaults and names file options FILE") {
  for (const char* sub : {"run", "plan", "step", "path", "tour", "calibrate", "compare", "world"}) {
    CAPTURE(sub);
    const Result r = run_courier({sub, "--help"});
    REQUIRE(r.status == 0);
    CHECK(r.out.find("FILE") != std::string::npos);
  }
  CHECK(run_courier({"calibrate", "--help"}).out.find("=2400") != std::string::npos);
  CHECK(run_courier({"plan", "--help"}).out.find("=64") != std::string::npos);
  CHECK(run_courier({"tour", "--help"}).out.find("=two-opt") != std::string::npos);
  CHECK(run_courier({"path", "--help"}).out.find("=larger-g") != std::string::npos);
  CHECK(run_courier({"--help"}).out.find("LEVEL=warn") != std::string::npos);
  CHECK(run_courier({"compare", "--help"}).out.find("20 per file") != std::string::npos);
  const Result text = run_courier({"run", "--help"});
  CHECK(text.out.find("TEXT") == std::string::npos);
  CHECK(text.out.find("--trace FILE") != std::string::npos);
}

TEST_CASE("plan takes --scheduler and --seed as run does") {
  const Result none = run_courier({"plan", kDefault, "--json", "--scheduler", "none"});
  REQUIRE(none.status == 0);
  CHECK(nlohmann::json::parse(none.out)["scheduler"] == "none");
  for (const char* seed : {"1", "7"}) {
    CAPTURE(seed);
    const Result plan = run_courier({"plan", kDefault, "--json", "--seed", seed});
    const Result run = run_courier({"run", kDefault, "--json", "--seed", seed});
    REQUIRE(plan.status == 0);
    REQUIRE(run.status == 0);
    const auto p = nlohmann::json::parse(plan.out);
    const auto r = nlohmann::json::parse(run.out);
    CHECK(p["predicted_completion"] == r["predicted_completion"]);
    CHECK(p["legs"] == r["legs"]);
  }
  CHECK(run_courier({"plan", kDefault, "--json", "--seed", "7"}).out !=
        run_courier({"plan", kDefault, "--json"}).out);
  CHECK(run_courier({"plan", kDefault, "--scheduler", "pr9"}).status == 2);
}

TEST_CASE("a mistyped subcommand or option is refused with the nearest name") {
  const Result sub = run_courier({"compair"});
  CHECK(sub.status == 2);
  CHECK(sub.err.find("unknown subcommand 'compair' (did you mean 'compare'?)") !=
        std::string::npos);
  const Result option = run_courier({"run", kDefault, "--sed", "3"});
  CHECK(option.status == 2);
  CHECK(option.err.find("unknown option '--sed' for 'run' (did you mean '--seed'?)") !=
        std::string::npos);
  CHECK(option.err.find("'3'") == std::string::npos);  // --sed's value, not an argument
  const Result tour = run_courier({"tour", kData + "/tsplib/burma14.tsp", "--methd=exact"});
  CHECK(tour.status == 2);
  CHECK(tour.err.find("did you mean '--method'?") != std::string::npos);
  // Nothing near: no suggestion.
  const Result far = run_courier({"frobnicate"});
  CHECK(far.status == 2);
  CHECK(far.err.find("did you mean") == std::string::npos);
  CHECK(far.err.find("expected one of: ") != std::string::npos);
}

TEST_CASE(
    "compare SCENARIO runs the documented 20 trials; one trial gives no interval or verdict") {
  const Result r = run_courier({"compare", kDefault, "--schedulers", "none,pr1", "--threads", "1"});
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("20 trials (1 template", 0) == 0);
  CHECK(r.out.find("+- ") != std::string::npos);
  const Result one = run_courier(
      {"compare", kDefault, "--schedulers", "none,pr1", "--trials", "1", "--threads", "1"});
  REQUIRE(one.status == 0);
  CHECK(one.out.rfind("1 trials", 0) == 0);
  CHECK(one.out.find("+- ") == std::string::npos);
  CHECK(one.out.find("better") == std::string::npos);
  CHECK(one.out.find("WORSE") == std::string::npos);
  CHECK(one.out.find("no worse") == std::string::npos);
  CHECK(one.out.find("none (1 trial") != std::string::npos);
  CHECK(r.out.find("bias = mean(predicted - simulated)") != std::string::npos);
}

TEST_CASE("run's table has units in its headers and defines the error's sign") {
  const Result text = run_courier({"run", kDefault});
  const Result json = run_courier({"run", kDefault, "--json"});
  REQUIRE(text.status == 0);
  for (const char* header :
       {"d (cells)", "scheduled (s)", "used (s)", "expansions", "predicted (s)", "simulated (s)"})
    CHECK_MESSAGE(text.out.find(header) != std::string::npos, header);
  CHECK(text.out.find("delib sch") == std::string::npos);
  const auto j = nlohmann::json::parse(json.out);
  const double p = j["predicted_completion"], s = j["simulated_completion"];
  CHECK(j["prediction_error"].get<double>() == doctest::Approx((p - s) / s));
  CHECK(text.out.find(fmt_percent((p - s) / s) + " (predicted - simulated) / simulated") !=
        std::string::npos);
}

TEST_CASE("world exports the generated grid: paths on the .map equal paths on the scenario") {
  const TempFile map("", "world.map");
  const Result r = run_courier({"world", kDefault, "--out", map.str()});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("wrote " + map.str() + ": 64 x 64") != std::string::npos);
  const std::string text = read_file(map.path);
  CHECK(text.rfind("type octile\nheight 64\nwidth 64\nmap\n", 0) == 0);
  // The start and every delivery, as printed, give the same A* paths on both.
  std::istringstream lines(r.out);
  std::string line, start;
  std::vector<std::string> deliveries;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "start") words >> start;
    if (first == "deliveries")
      for (std::string w; words >> w;)
        if (w.find(',') != std::string::npos) deliveries.push_back(w);
  }
  REQUIRE(!start.empty());
  REQUIRE(deliveries.size() == 12);
  for (const std::string& to : deliveries) {
    CAPTURE(to);
    const Result a = run_courier({"path", kDefault, "--from", start, "--to", to, "--json"});
    const Result b = run_courier({"path", map.str(), "--from", start, "--to", to, "--json"});
    REQUIRE(a.status == 0);
    CHECK(a.out == b.out);
  }
  // --seed changes the world.
  const TempFile other("", "other.map");
  REQUIRE(run_courier({"world", kDefault, "--out", other.str(), "--seed", "9"}).status == 0);
  CHECK(read_file(other.path) != text);
  CHECK(run_courier({"world", kDefault}).status == 2);  // --out is required
}

TEST_CASE("path --scen solves Moving AI problems: ours equals BFS and lies between octile bounds") {
  const std::string map = kData + "/movingai/dao/arena.map";
  const Result r = run_courier({"path", map, "--scen", map + ".scen", "--json"});
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["problems"].size() > 100);
  for (const auto& p : j["problems"]) {
    CHECK(p["length"] == p["bfs"]);
    CHECK(p["length"].get<double>() >= p["octile"].get<double>() - 1e-4);
    CHECK(p["length"].get<double>() <= std::sqrt(2.0) * p["octile"].get<double>() + 1e-4);
  }
  CHECK(j["within_bounds"] == true);
  const Result first = run_courier({"path", map, "--scen", map + ".scen", "--problems", "10"});
  REQUIRE(first.status == 0);
  CHECK(first.out.find("10 of ") != std::string::npos);
  CHECK(first.out.find("every path equals BFS") != std::string::npos);
  // Problems of another map: refused, naming the .scen file.
  const std::string other = kData + "/movingai/mapf/random-32-32-20-random-1.scen";
  const Result wrong = run_courier({"path", map, "--scen", other});
  CHECK(wrong.status == 2);
  CHECK(wrong.err.find(other) != std::string::npos);
  CHECK(wrong.err.find("32 x 32") != std::string::npos);
  CHECK(run_courier({"path", map, "--scen", map + ".scen", "--from", "1,1"}).status == 2);
}

TEST_CASE("tour shows the gap to TSPLIB's published optimum, and only for TSPLIB's instances") {
  const Result exact =
      run_courier({"tour", kData + "/tsplib/burma14.tsp", "--method", "exact", "--json"});
  REQUIRE(exact.status == 0);
  const auto e = nlohmann::json::parse(exact.out);
  CHECK(e["optimum"] == 3323);
  CHECK(e["gap"] == 0.0);
  const Result two_opt = run_courier({"tour", kData + "/tsplib/berlin52.tsp", "--json"});
  const auto t = nlohmann::json::parse(two_opt.out);
  CHECK(t["optimum"] == 7542);
  CHECK(t["gap"].get<double>() == doctest::Approx(t["length"].get<double>() / 7542 - 1));
  CHECK(t["gap"].get<double>() >= 0);
  const Result text = run_courier({"tour", kData + "/tsplib/berlin52.tsp"});
  CHECK(text.out.find("published optimum 7542 (TSPLIB): gap +") != std::string::npos);
  // The same cities under another name, or another size under a listed name: no optimum.
  std::string renamed = read_file(kData + "/tsplib/berlin52.tsp");
  renamed.replace(renamed.find("berlin52"), 8, "mycities");
  const TempFile mine(renamed, "mine.tsp");
  const Result unknown = run_courier({"tour", mine.str(), "--json"});
  REQUIRE(unknown.status == 0);
  CHECK(!nlohmann::json::parse(unknown.out).contains("optimum"));
  const TempFile small(
      "NAME: berlin52\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n"
      "NODE_COORD_SECTION\n1 0 0\n2 3 0\n3 0 4\nEOF\n",
      "small.tsp");
  const Result impostor = run_courier({"tour", small.str(), "--json"});
  REQUIRE(impostor.status == 0);
  CHECK(!nlohmann::json::parse(impostor.out).contains("optimum"));
}

// ---- The interval in the text, and the small points of issue 24 ----

namespace {

// "%.1f" of x, as run's and plan's text print the completion and its interval.
std::string one_decimal(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", x);
  return text;
}

std::string interval_text(const nlohmann::json& j) {
  return "(90%: " + one_decimal(j["prediction_interval"][0]) + "-" +
         one_decimal(j["prediction_interval"][1]) + ")";
}

}  // namespace

// ---- page: the interval and the prediction each figure is, in run's and plan's text ----

TEST_CASE("run's and plan's text give the prediction's 90% interval as --json has it") {
  const Result run_json = run_courier({"run", kDefault, "--json"});
  REQUIRE(run_json.status == 0);
  const auto j = nlohmann::json::parse(run_json.out);
  REQUIRE(j.contains("prediction_interval"));
  const Result run = run_courier({"run", kDefault});
  REQUIRE(run.status == 0);
  const double simulated = j["simulated_completion"];
  const bool inside =
      simulated >= j["prediction_interval"][0] && simulated <= j["prediction_interval"][1];
  CHECK(run.out.find("completion: predicted " + one_decimal(j["predicted_completion"]) + " s " +
                     interval_text(j) + ", simulated " + one_decimal(simulated) +
                     " s: " + (inside ? "inside" : "outside") +
                     " the 90% interval; prediction error ") != std::string::npos);
  CHECK(run.out.find("predicted begin and end: up front, pr1's schedule") != std::string::npos);

  const Result plan_json = run_courier({"plan", kDefault, "--json"});
  const auto p = nlohmann::json::parse(plan_json.out);
  CHECK(p["prediction_interval"] == j["prediction_interval"]);
  const Result plan = run_courier({"plan", kDefault});
  REQUIRE(plan.status == 0);
  CHECK(plan.out.rfind("scheduler pr1: predicted completion " +
                           one_decimal(p["predicted_completion"]) + " s " + interval_text(p) +
                           ", profile built-in\n",
                       0) == 0);
  // A profile written in the scenario measured no spread: it says so.
  const Result abstract =
      run_courier({"plan", std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/abstract.yaml"});
  CHECK(abstract.out.rfind("scheduler pr1: predicted completion 26.0 s (no interval: the profile "
                           "measured no spread of legs), profile scenario\n",
                           0) == 0);
  const Result inline_run = run_courier(
      {"run", std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/paper-profile.yaml"});
  REQUIRE(inline_run.status == 0);
  CHECK(
      inline_run.out.find(" s (no interval: the profile measured no spread of legs), simulated ") !=
      std::string::npos);
}

TEST_CASE("a run's text says which prediction each figure is: up front, after improvement") {
  const std::string pr2 =
      std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/tour-improvement.yaml";
  const Result json = run_courier({"run", pr2, "--json"});
  REQUIRE(json.status == 0);
  const auto j = nlohmann::json::parse(json.out);
  REQUIRE(j.contains("predicted_after_improvement"));
  const Result text = run_courier({"run", pr2});
  REQUIRE(text.status == 0);
  CHECK(text.out.find("completion: predicted up front " + one_decimal(j["predicted_completion"]) +
                      " s " + interval_text(j) + ", after tour improvement " +
                      one_decimal(j["predicted_after_improvement"]) + " s, simulated " +
                      one_decimal(j["simulated_completion"]) + " s: ") != std::string::npos);
  CHECK(text.out.find("(predicted - simulated) / simulated, up front\n") != std::string::npos);
  // The table's predicted columns are the re-planned schedule: its last end is the figure after
  // improvement, and the legend line says so.
  CHECK(j["simulation"]["legs"].back()["predicted_end"] == j["predicted_after_improvement"]);
  CHECK(text.out.find("predicted begin and end: after tour improvement, Sched-1 re-planned on "
                      "the improved tour") != std::string::npos);
  const Result plan = run_courier({"plan", pr2});
  CHECK(plan.out.find("up front: '(expected)' legs are the expected improved tour's") !=
        std::string::npos);
}

TEST_CASE("a closed loop's text calls its allotments the latest decision's, counting them") {
  const courier::testing::ScratchDir dir{"courier_cli_test"};
  const std::string trace = dir.file("cl.jsonl").string();
  const Result text = run_courier({"run", kDefault, "--scheduler", "pr1-cl", "--trace", trace});
  REQUIRE(text.status == 0);
  int decisions = 0;
  std::istringstream lines(read_file(trace));
  for (std::string line; std::getline(lines, line);)
    decisions += nlohmann::json::parse(line).contains("predicted_completion") ? 1 : 0;
  CHECK(decisions > 0);
  // Every traced decision counts, and so do those that let a slice plan on (no event of their own).
  const std::string said = "scheduled: the closed loop's latest allotment (";
  const auto at = text.out.find(said);
  REQUIRE(at != std::string::npos);
  CHECK(std::stoi(text.out.substr(at + said.size())) >= decisions);
}

TEST_CASE("run, plan and the trace record the profile used: built-in, scenario, file or auto") {
  const courier::testing::ScratchDir dir{"courier_cli_test"};
  const std::string standard =
      std::string(COURIER_SOURCE_DIR) + "/scenarios/profiles/standard.yaml";
  const std::string file =
      dir.write("file.yaml", "world: {width: 64, height: 64}\ndeliveries: 4\nprofile: {file: " +
                                 standard + "}\n")
          .string();
  // A world the built-in profile was not measured on: auto (calibrated here, a second).
  const std::string small =
      dir.write("small.yaml",
                "world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 4\n")
          .string();
  struct Case {
    std::string scenario, source, detail;
  };
  const Result auto_plan = run_courier({"plan", small, "--json"});
  REQUIRE(auto_plan.status == 0);
  const std::string key = nlohmann::json::parse(auto_plan.out)["profile"].value("key", "");
  CHECK(key.size() == 32);
  const std::vector<Case> cases = {
      {kDefault, "built-in", ""},
      {std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/paper-profile.yaml", "scenario", ""},
      {file, "file", standard},
      {small, "auto", key}};
  for (const Case& c : cases) {
    CAPTURE(c.scenario);
    const std::string text = c.detail.empty() ? c.source : c.source + " " + c.detail;
    const Result plan = run_courier({"plan", c.scenario, "--json"});
    REQUIRE(plan.status == 0);
    const auto p = nlohmann::json::parse(plan.out)["profile"];
    CHECK(p["source"] == c.source);
    if (c.source == "file") CHECK(p["file"] == c.detail);
    if (c.source == "auto") CHECK(p["key"] == c.detail);
    CHECK(p.size() == (c.detail.empty() ? 1U : 2U));
    const Result run = run_courier({"run", c.scenario, "--json"});
    REQUIRE(run.status == 0);
    CHECK(nlohmann::json::parse(run.out)["profile"] == p);
    const Result plan_text = run_courier({"plan", c.scenario});
    CHECK(plan_text.out.substr(0, plan_text.out.find('\n')).ends_with(", profile " + text));
    const Result run_text = run_courier({"run", c.scenario});
    CHECK(run_text.out.substr(0, run_text.out.find('\n')).ends_with(", profile " + text));
    const std::string trace = dir.file("trace.jsonl").string();
    REQUIRE(run_courier({"run", c.scenario, "--trace", trace}).status == 0);
    const std::string header = read_file(trace).substr(0, read_file(trace).find('\n'));
    CHECK(nlohmann::json::parse(header)["profile"] == p);
  }
}

TEST_CASE("plan's table prints times in fixed decimals, distances of grid legs whole") {
  const Result plan = run_courier({"plan", kDefault});
  REQUIRE(plan.status == 0);
  std::istringstream lines(plan.out);
  std::string line;
  std::getline(lines, line);  // scheduler ...
  std::getline(lines, line);  // the header
  CHECK(line.find("distance") != std::string::npos);
  int rows = 0;
  while (std::getline(lines, line) && line.rfind("(", 0) != 0) {
    std::istringstream words(line);
    std::string leg, distance, deliberation, begin, end;
    REQUIRE(static_cast<bool>(words >> leg >> distance >> deliberation >> begin >> end));
    CAPTURE(line);
    CHECK(distance.find('.') == std::string::npos);
    for (const std::string& x : {deliberation, begin, end}) {
      REQUIRE(x.find('.') != std::string::npos);
      CHECK(x.size() - x.find('.') == 3);  // two decimals, as run prints them
    }
    ++rows;
  }
  CHECK(rows == 12);
  CHECK(plan.out.find("t = 0 .. ") != std::string::npos);
}

TEST_CASE("path's text calls a path complete when it reaches the goal") {
  // On an open row, A* reaches the goal by its 4th expansion and would take
  // it off the open list (proving the path shortest) at its 5th.
  const std::string map = std::string(COURIER_DATA_DIR) + "/movingai/mapf/random-32-32-20.map";
  const std::vector<std::string> args{"path", map, "--from", "0,0", "--to", "4,0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = args;
    all.insert(all.end(), extra.begin(), extra.end());
    return run_courier(all);
  };
  const Result reached = with({"--expansions", "4"});
  REQUIRE(reached.status == 0);
  CHECK(reached.out.rfind("complete path from 0,0 to 4,0: 4 moves", 0) == 0);
  CHECK(reached.out.find("interrupted before proving it shortest") != std::string::npos);
  const auto j = nlohmann::json::parse(with({"--expansions", "4", "--json"}).out);
  CHECK(j["path"].back() == nlohmann::json::array({4, 0}));
  CHECK(j["complete"] == false);  // the search's outcome, as before
  const Result proved = with({"--expansions", "5"});
  CHECK(proved.out.rfind("complete path from 0,0 to 4,0: 4 moves", 0) == 0);
  CHECK(proved.out.find("interrupted") == std::string::npos);
  const Result short_of = with({"--expansions", "2"});
  CHECK(short_of.out.rfind("partial path from 0,0 to 4,0", 0) == 0);
}

TEST_CASE("an abbreviated option is suggested by the option it begins") {
  const Result sched = run_courier({"run", kDefault, "--sched", "pr2"});
  CHECK(sched.status == 2);
  CHECK(sched.err.find("unknown option '--sched' for 'run' (did you mean '--scheduler'?)") !=
        std::string::npos);
  const Result two = run_courier({"calibrate", "--max", "5"});
  CHECK(two.status == 2);
  CHECK(two.err.find("did you mean '--max-locations'?") != std::string::npos);
  const Result several = run_courier({"calibrate", "--pl", "5"});
  CHECK(several.status == 2);
  CHECK(several.err.find("did you mean one of '--planner', '--plots'") != std::string::npos);
  const Result sub = run_courier({"comp"});
  CHECK(sub.err.find("unknown subcommand 'comp' (did you mean 'compare'?)") != std::string::npos);
}

TEST_CASE("help names values with words, never CLI11's type names") {
  for (const char* sub :
       {"run", "plan", "step", "path", "tour", "calibrate", "compare", "world", "view"}) {
    CAPTURE(sub);
    const Result r = run_courier({sub, "--help"});
    REQUIRE(r.status == 0);
    for (const char* token : {"UINT", "INT", "FLOAT", "TEXT", "POSITIVE", "=[]", "FILE:FILE"})
      CHECK_MESSAGE(r.out.find(token) == std::string::npos, token);
  }
  const Result run = run_courier({"run", "--help"});
  for (const char* token :
       {"--seed N ", "--break-at-event N ", "--break-at-time T ", "--csv FILE "})
    CHECK_MESSAGE(run.out.find(token) != std::string::npos, token);
  const Result calibrate = run_courier({"calibrate", "--help"});
  for (const char* token : {"--merge FILE ...", "--threads N ", "--shard I/N ", "--legs N=2400"})
    CHECK_MESSAGE(calibrate.out.find(token) != std::string::npos, token);
  CHECK(run_courier({"path", "--help"}).out.find("--ties {larger-g,smaller-g}=larger-g") !=
        std::string::npos);
  // "N" options still refuse a sign, as CLI11's unsigned ones did.
  CHECK(run_courier({"calibrate", "--threads", "-1"}).status == 2);
  CHECK(run_courier({"path", kDefault, "--from", "0,0", "--to", "1,1", "--problems", "-2"})
            .err.find("non-negative") != std::string::npos);
}

TEST_CASE("compare --csv's help lists every column the CSV has") {
  const std::string dir = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "courier_cli_csv_XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    return pattern;
  }();
  const std::string csv = dir + "/trials.csv";
  REQUIRE(run_courier({"compare", kDefault, "--trials", "1", "--schedulers", "pr1", "--threads",
                       "1", "--no-progress", "--csv", csv})
              .status == 0);
  std::string header = read_file(csv);
  header = header.substr(0, header.find('\n'));
  std::filesystem::remove_all(dir);
  CHECK(std::count(header.begin(), header.end(), ',') == 13);  // 14 columns
  const Result help = run_courier({"compare", "--help"});
  CHECK(help.out.find(header) != std::string::npos);
}

TEST_CASE("courier alone lists the subcommands, one line each, and exits 2") {
  const Result bare = run_courier({});
  CHECK(bare.status == 2);
  CHECK(bare.out.empty());
  CHECK(bare.err.rfind("courier: a subcommand is required, one of:\n", 0) == 0);
  for (const char* sub :
       {"run", "path", "plan", "tour", "calibrate", "compare", "step", "view", "world"})
    CHECK_MESSAGE(bare.err.find(std::string("\n  ") + sub + " ") != std::string::npos, sub);
  CHECK(bare.err.find("  run         Schedule deliberation for a scenario") != std::string::npos);
  CHECK(run_courier({"--log-level", "info"}).err == bare.err);
}

TEST_CASE("calibrate --scenario keeps an explicit --max-locations, else the scenario's locations") {
  const TempFile scenario("world: {width: 24, height: 20, obstacle_density: 0.2}\ndeliveries: 5\n");
  auto last_kappa = [&](std::vector<std::string> extra) {
    const std::string out = (scenario.dir.path() / "profile.yaml").string();
    std::vector<std::string> args{
        "calibrate", "--scenario", scenario.str(), "--legs", "300", "--tour-trials", "2",
        "--out",     out,          "--log-level",  "error"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_courier(args);
    REQUIRE(r.status == 0);
    const std::string text = read_file(out);
    const std::size_t table = text.find("  kappa:\n");
    REQUIRE(table != std::string::npos);
    const std::size_t end = text.find("  lambda:", table);
    const std::size_t row = text.rfind("    - [", end);
    return std::stoi(text.substr(row + 7));
  };
  CHECK(last_kappa({}) == 6);  // 5 deliveries and the start
  CHECK(last_kappa({"--max-locations", "9"}) == 9);
}

TEST_CASE("a Moving AI map is a scenario wherever one is: its world, 12 deliveries, profile auto") {
  const std::string map = std::string(COURIER_DATA_DIR) + "/movingai/mapf/random-32-32-20.map";
  // The same scenario written out: named for the map, its defaults.
  const courier::testing::ScratchDir dir{"courier_cli_test"};
  const std::string yaml =
      dir.write("random-32-32-20.yaml", "world: {map: " + map + "}\ndeliveries: 12\n").string();
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--set", "deliveries=5", "--set", "seed=3"}}) {
    std::vector<std::string> from_map{"run", map, "--json"}, from_yaml{"run", yaml, "--json"};
    from_map.insert(from_map.end(), extra.begin(), extra.end());
    from_yaml.insert(from_yaml.end(), extra.begin(), extra.end());
    const Result a = run_courier(from_map);
    REQUIRE_MESSAGE(a.status == 0, a.err);
    CHECK(a.out == run_courier(from_yaml).out);
    const auto j = nlohmann::json::parse(a.out);
    CHECK(j["profile"]["source"] == "auto");
    CHECK(j["legs"].size() == (extra.empty() ? 12U : 5U));
    CHECK(j["simulation"]["scenario"] == "random-32-32-20");
  }
  const Result plan = run_courier({"plan", map});
  CHECK(plan.status == 0);
  // compare takes several maps; each is its own template.
  const std::string csv = (dir.path() / "t.csv").string();
  const Result compare = run_courier({"compare", map, map, "--trials", "2", "--schedulers", "pr1",
                                      "--set", "deliveries=4", "--no-progress", "--csv", csv});
  REQUIRE_MESSAGE(compare.status == 0, compare.err);
  const std::string rows = read_file(csv);
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 1 + 2 * 2);
  // A map that is not there is named, with status 2.
  const std::string missing = (dir.path() / "no-such.map").string();
  const Result gone = run_courier({"run", missing});
  CHECK(gone.status == 2);
  CHECK(gone.err.find(missing) != std::string::npos);
  CHECK(gone.out.empty());
}

// ---- the workbench's small points (issue 24, item 8) ----

TEST_CASE("the stepper's state calls a path that reaches its goal so, as path does") {
  // Leg 2 of the default run: its search stopped before proving its path
  // shortest, yet the robot follows it to the delivery with no fallback.
  const auto j = nlohmann::json::parse(run_courier({"run", kDefault, "--json"}).out);
  const auto& leg = j["simulation"]["legs"][1];
  REQUIRE(leg["path_complete"] == false);
  REQUIRE(leg["fallback_cells"] == 0);
  const TempFile commands("step 30\nstate\n", "commands.txt");
  const Result r = run_courier({"step", kDefault, "--commands", commands.str()});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("leg 2 of 12:") != std::string::npos);
  CHECK(r.out.find("expansions, path to the goal (not proven shortest)\n") != std::string::npos);
  CHECK(r.out.find("path partial") == std::string::npos);
}
