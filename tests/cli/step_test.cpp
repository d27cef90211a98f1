// `courier step`: the interactive stepper, driven by command files in-process
// (courier_main) and by piped stdin through the real binary.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"
#include "tools/cli/app.hpp"

namespace {

using courier::testing::Result;
using courier::testing::run_courier;

const std::string kDefault = std::string(COURIER_SOURCE_DIR) + "/scenarios/default.yaml";

// A scratch file in a folder of its own, removed with it.
struct TempFile {
  courier::testing::ScratchDir dir{"courier_step_test"};
  std::filesystem::path path;
  explicit TempFile(const std::string& text, const std::string& name = "commands.txt")
      : path(dir.write(name, text)) {}
  std::string str() const { return path.string(); }
};

// `courier step SCENARIO --commands FILE [extra...]` with `commands` in FILE.
Result step(const std::string& commands, std::vector<std::string> extra = {},
            const std::string& scenario = kDefault) {
  const TempFile file(commands);
  std::vector<std::string> args{"step", scenario, "--commands", file.str()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_courier(args);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct EventLine {
  long number;
  double time;
  std::string kind;
  int leg;
  int x, y;
  std::string detail;
};

// A cell written "(x,y)".
bool parse_cell(const std::string& word, int& x, int& y) {
  char close = 0;
  return std::sscanf(word.c_str(), "(%d,%d%c", &x, &y, &close) == 3 && close == ')';
}

// Event lines are the ones that read: number, time, kind, "leg", leg, (x,y), detail.
// (No std::regex: g++ 12 warns falsely inside it under the sanitizers.)
std::vector<EventLine> events_of(const std::string& text) {
  std::vector<EventLine> events;
  for (const std::string& line : lines_of(text)) {
    std::istringstream words(line);
    EventLine e{};
    std::string leg_word, cell;
    if (!(words >> e.number >> e.time >> e.kind >> leg_word >> e.leg >> cell) ||
        leg_word != "leg" || !parse_cell(cell, e.x, e.y))
      continue;
    std::getline(words >> std::ws, e.detail);
    events.push_back(e);
  }
  return events;
}

// The number after `key` in `text` (the first occurrence after `from`).
double number_after(const std::string& text, const std::string& key, std::size_t from = 0) {
  const std::size_t at = text.find(key, from);
  REQUIRE_MESSAGE(at != std::string::npos, "no '" << key << "' in:\n" << text);
  return std::stod(text.substr(at + key.size()));
}

struct RobotCell {
  int x, y;
};

RobotCell robot_in_state(const std::string& text) {
  const std::size_t at = text.find("\nrobot (");
  REQUIRE_MESSAGE(at != std::string::npos, "no robot line in:\n" << text);
  RobotCell c{};
  const std::string rest = text.substr(at + 7, text.find('\n', at + 1) - at - 7);
  REQUIRE(parse_cell(rest, c.x, c.y));
  return c;
}

}  // namespace

TEST_CASE("step 5 prints five event lines numbered 1 to 5 in time order") {
  const Result r = step("step 5\n");
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto events = events_of(r.out);
  REQUIRE(events.size() == 5);
  for (std::size_t i = 0; i < events.size(); ++i) {
    CHECK(events[i].number == static_cast<long>(i + 1));
    if (i > 0) CHECK(events[i].time >= events[i - 1].time);
    CHECK(
        (events[i].kind == "slice_end" || events[i].kind == "depart" || events[i].kind == "move"));
  }
}

TEST_CASE("step with no count runs one event, and repeated steps continue the numbering") {
  const auto events = events_of(step("step\nstep 2\nstep\n").out);
  REQUIRE(events.size() == 4);
  for (std::size_t i = 0; i < events.size(); ++i)
    CHECK(events[i].number == static_cast<long>(i + 1));
  // The same four events as one `step 4`.
  const auto at_once = events_of(step("step 4\n").out);
  REQUIRE(at_once.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(at_once[i].time == events[i].time);
    CHECK(at_once[i].kind == events[i].kind);
    CHECK(at_once[i].detail == events[i].detail);
  }
}

TEST_CASE("until T runs every event at or before T and stops before the first later one") {
  // Pick T between two events the run really has, so both sides are tested.
  const auto events = events_of(step("step 60\n").out);
  REQUIRE(events.size() == 60);
  std::size_t cut = 30;
  while (cut < events.size() && events[cut].time == events[cut - 1].time) ++cut;
  REQUIRE(cut < events.size());
  const double t = (events[cut - 1].time + events[cut].time) / 2;
  const Result r = step("until " + std::to_string(t) + "\nstate\n");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("ran " + std::to_string(cut) + " event") != std::string::npos);
  const std::size_t state = r.out.find("\ntime ");
  REQUIRE(state != std::string::npos);
  CHECK(number_after(r.out, "\ntime ", 0) <= t);
  CHECK(number_after(r.out, ", next at t = ", state) > t);
  CHECK(number_after(r.out, "time ", state) == doctest::Approx(events[cut - 1].time).epsilon(1e-3));
}

TEST_CASE("until 10 leaves the clock at or before 10 and the next event after 10") {
  const Result r = step("until 10\nstate\n");
  REQUIRE(r.status == 0);
  const std::size_t state = r.out.find("\ntime ");
  REQUIRE(state != std::string::npos);
  CHECK(number_after(r.out, "\ntime ") <= 10);
  CHECK(number_after(r.out, ", next at t = ", state) > 10);
}

TEST_CASE("next depart stops right after the first depart event") {
  const Result r = step("next depart\nstate\n");
  REQUIRE(r.status == 0);
  const auto stopped = events_of(r.out);
  REQUIRE(stopped.size() == 1);
  CHECK(stopped[0].kind == "depart");
  CHECK(stopped[0].leg == 1);
  // Stepping the same number of events one by one: the last is that depart, none before it.
  const auto all = events_of(step("step " + std::to_string(stopped[0].number) + "\n").out);
  REQUIRE(all.size() == static_cast<std::size_t>(stopped[0].number));
  for (std::size_t i = 0; i + 1 < all.size(); ++i) CHECK(all[i].kind != "depart");
  CHECK(all.back().kind == "depart");
  CHECK(all.back().time == stopped[0].time);
  // And the robot is now travelling leg 1.
  CHECK(r.out.find("leg 1 of 12") != std::string::npos);
  CHECK(r.out.find("moving ") != std::string::npos);
  // `next leg` is the same as `next depart`.
  CHECK(events_of(step("next leg\n").out)[0].number == stopped[0].number);
}

TEST_CASE("next arrival stops at the move onto the leg's goal") {
  const Result r = step("next arrival\nstate\nnext arrival\n");
  REQUIRE(r.status == 0);
  const auto stops = events_of(r.out);
  REQUIRE(stops.size() == 2);
  CHECK(stops[0].kind == "move");
  CHECK(stops[0].detail.find("arrival") != std::string::npos);
  CHECK(stops[1].number > stops[0].number);
  CHECK(stops[1].leg == 2);
  // The state printed after the first arrival names that cell as leg 1's goal.
  const std::string goal =
      "(" + std::to_string(stops[0].x) + "," + std::to_string(stops[0].y) + ")";
  const auto leg2 = r.out.find("leg 2 of 12: " + goal);
  CHECK(leg2 != std::string::npos);
  CHECK(r.out.find("1 of 12 legs done") != std::string::npos);
}

TEST_CASE("next slice_end and next move stop right after an event of that kind") {
  for (const char* kind : {"slice_end", "move"}) {
    CAPTURE(kind);
    const auto events = events_of(step(std::string("next ") + kind + "\n").out);
    REQUIRE(events.size() == 1);
    CHECK(events[0].kind == kind);
  }
}

TEST_CASE("state shows the robot in the cell where the map draws R") {
  for (const char* commands :
       {"state\nmap\n", "step 40\nstate\nmap\n", "until 200\nstate\nmap\n"}) {
    CAPTURE(commands);
    const Result r = step(commands);
    REQUIRE(r.status == 0);
    const RobotCell robot = robot_in_state(r.out);
    // The map is the 64 rows of 64 characters after the state.
    std::vector<std::string> rows;
    for (const std::string& line : lines_of(r.out))
      if (line.size() == 64 && line.find_first_not_of(".#*RG123456789abcD") == std::string::npos)
        rows.push_back(line);
    REQUIRE(rows.size() == 64);
    int count = 0;
    for (const auto& row : rows) count += static_cast<int>(std::count(row.begin(), row.end(), 'R'));
    CHECK(count == 1);
    CHECK(rows[robot.y][robot.x] == 'R');
  }
}

TEST_CASE("map shows a 64 x 64 window around the robot on worlds bigger than 64") {
  const TempFile big(
      "name: big\nseed: 5\nworld: {width: 150, height: 90, obstacle_density: 0.2}\n"
      "deliveries: 4\nscheduler: pr1\n",
      "big.yaml");
  for (const char* commands : {"map\nstate\n", "next arrival\nstep 30\nmap\nstate\n"}) {
    CAPTURE(commands);
    const Result r = step(commands, {}, big.str());
    REQUIRE(r.status == 0);
    const std::size_t at = r.out.find("\ncolumns ");
    REQUIRE(at != std::string::npos);
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0, w = 0, h = 0;
    REQUIRE(std::sscanf(r.out.c_str() + at + 1, "columns %d..%d, rows %d..%d of %d x %d", &x0, &x1,
                        &y0, &y1, &w, &h) == 6);
    CHECK(w == 150);
    CHECK(h == 90);
    CHECK(x1 - x0 == 63);
    CHECK(y1 - y0 == 63);
    CHECK(x0 >= 0);
    CHECK(x1 < 150);
    CHECK(y0 >= 0);
    CHECK(y1 < 90);
    std::vector<std::string> rows;
    for (const std::string& line : lines_of(r.out))
      if (line.size() == 64 && line.find_first_not_of(".#*RG1234D") == std::string::npos)
        rows.push_back(line);
    REQUIRE(rows.size() == 64);
    const RobotCell robot = robot_in_state(r.out);
    REQUIRE(robot.x >= x0);
    REQUIRE(robot.x <= x1);
    REQUIRE(robot.y >= y0);
    REQUIRE(robot.y <= y1);
    CHECK(rows[robot.y - y0][robot.x - x0] == 'R');
  }
}

TEST_CASE("map draws the robot, the goal and the planned path while a leg is travelled") {
  const Result r = step("next depart\nmap\n");
  REQUIRE(r.status == 0);
  CHECK(r.out.find('R') != std::string::npos);
  CHECK(r.out.find('G') != std::string::npos);
  CHECK(r.out.find("R robot, G goal") != std::string::npos);
}

TEST_CASE("the same commands give the same transcript") {
  const std::string commands =
      "step 7\nuntil 150\nnext arrival\nstate\nmap\nschedule\nstep 3\nsummary\n";
  const Result a = step(commands);
  const Result b = step(commands);
  REQUIRE(a.status == 0);
  CHECK(a.out == b.out);
  CHECK(a.err == b.err);
  CHECK(events_of(a.out).size() > 10);
}

// A small Pr-II scenario: tour improvement first, then re-planned legs.
const char* const kPr2 =
    "name: pr2\nseed: 3\nworld: {width: 40, height: 30, obstacle_density: 0.2}\ndeliveries: 8\n"
    "scheduler: pr2\ntour_profile: {optimal_length: 120.0, lambda: 0.29, exchange_time: 0.2}\n";

TEST_CASE("run then summary prints what courier run prints for the same scenario") {
  const TempFile pr2(kPr2, "pr2.yaml");
  for (const std::string scheduler : {"pr1", "none", "plan-first", "greedy", "pr2"}) {
    CAPTURE(scheduler);
    const std::string scenario = scheduler == "pr2" ? pr2.str() : kDefault;
    const Result reference = run_courier({"run", scenario, "--scheduler", scheduler});
    REQUIRE(reference.status == 0);
    const Result r = step("step 3\nrun\nsummary\n", {"--scheduler", scheduler}, scenario);
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    REQUIRE(r.out.size() >= reference.out.size());
    CHECK(r.out.substr(r.out.size() - reference.out.size()) == reference.out);
    CHECK(r.out.find("run complete after") != std::string::npos);
  }
}

TEST_CASE("--seed gives a different world, the same as courier run --seed") {
  const Result reference = run_courier({"run", kDefault, "--seed", "7"});
  const Result r = step("run\nsummary\n", {"--seed", "7"});
  REQUIRE(r.status == 0);
  CHECK(r.out.substr(r.out.size() - reference.out.size()) == reference.out);
  CHECK(r.out.find("(seed 7)") != std::string::npos);
}

TEST_CASE("stepping past the end runs every event once and then says the run is over") {
  const Result all = step("run\nsummary\n");
  const double events = number_after(all.out, "run complete after ");
  const Result r = step("step 1000000\nstep\nnext depart\nstate\n");
  REQUIRE(r.status == 0);
  const auto lines = events_of(r.out);
  CHECK(static_cast<double>(lines.size()) == events);
  CHECK(lines.back().number == static_cast<long>(events));
  CHECK(r.out.find("the run is over") != std::string::npos);
  CHECK(r.out.find("every delivery made") != std::string::npos);
  CHECK(r.out.find("INVARIANT") == std::string::npos);
}

TEST_CASE("state waits for tour improvement until its slice ends, then for leg 1's deliberation") {
  const TempFile pr2(kPr2, "pr2.yaml");
  const Result r = step("state\nnext slice_end\nstate\nschedule\n", {}, pr2.str());
  REQUIRE(r.status == 0);
  const auto tour = r.out.find("waiting for tour improvement");
  const auto slice = r.out.find("tour improvement: ");
  const auto leg1 = r.out.find("waiting for leg 1's deliberation");
  REQUIRE(tour != std::string::npos);
  REQUIRE(slice != std::string::npos);
  REQUIRE(leg1 != std::string::npos);
  CHECK(tour < slice);
  CHECK(slice < leg1);
  CHECK(r.out.find("re-planned for the improved tour") != std::string::npos);
}

TEST_CASE("schedule lists every leg with its prediction and what is realised so far") {
  const Result r = step("next arrival\nschedule\n");
  REQUIRE(r.status == 0);
  const auto lines = lines_of(r.out);
  int rows = 0;
  for (const auto& line : lines) {
    std::istringstream words(line.front() == '>' ? line.substr(1) : line);
    int leg = 0, d = 0;
    if (words >> leg >> d && leg >= 1 && leg <= 12) ++rows;
  }
  CHECK(rows == 12);
  CHECK(r.out.find("scheduler pr1: predicted completion") != std::string::npos);
  // Leg 2 is current (leg 1 done): marked, with no simulated end yet.
  bool marked = false;
  for (const auto& line : lines)
    if (line.rfind(">    2 ", 0) == 0) marked = line.substr(line.size() - 1) == "-";
  CHECK(marked);
}

TEST_CASE("a bad command in a script exits 2 naming the script's line, after what came before") {
  for (const char* bad : {"bogus", "step x", "step 0", "step 1 2", "until", "until soon",
                          "next nothing", "st", "state now"}) {
    CAPTURE(bad);
    const TempFile file(std::string("# a comment\nstep 2\n\n") + bad + "\nstep\n");
    const Result r = run_courier({"step", kDefault, "--commands", file.str()});
    CHECK(r.status == 2);
    CHECK(lines_of(r.err).size() == 1);
    CHECK(r.err.rfind("courier: " + file.str() + ":4: ", 0) == 0);
    const auto events = events_of(r.out);
    CHECK(events.size() == 2);  // the script stopped at line 4
  }
  CHECK(step("bogus\n").err.find("unknown command 'bogus' (try 'help')") != std::string::npos);
  CHECK(step("st\n").err.find("ambiguous command 'st': step, state") != std::string::npos);
}

TEST_CASE("one-letter abbreviations and unambiguous prefixes do what the full commands do") {
  const Result full = step("step 3\nuntil 40\nnext depart\nstate\nmap\nschedule\nsummary\nrun\n");
  const Result letters = step("s 3\nu 40\nn depart\nt\nm\np\ny\nr\n");
  const Result prefixes = step("ste 3\nun 40\nne depart\nsta\nma\nsc\nsu\nru\n");
  REQUIRE(full.status == 0);
  CHECK(letters.out == full.out);
  CHECK(prefixes.out == full.out);
  CHECK(step("q\nstep\n").out.find("slice_end") == std::string::npos);
  CHECK(step("h\n").out == step("help\n").out);
  CHECK(step("?\n").out == step("help\n").out);
  CHECK(step("c\n").out == step("run\n").out);
}

TEST_CASE("summary mid-run reports only what has happened") {
  // After the first event (leg 1's slice ends), leg 2's slice may have begun
  // but has not ended, and nothing has been simulated to completion.
  const Result r = step("step 1\nsummary\nrun\nsummary\n");
  REQUIRE(r.status == 0);
  const auto mid = r.out.find("completion: predicted");
  REQUIRE(mid != std::string::npos);
  const std::string first = r.out.substr(0, r.out.find('\n', mid));
  CHECK(first.find("simulated not known yet") != std::string::npos);
  CHECK(first.find("prediction error") == std::string::npos);
  CHECK(first.find("totals so far") != std::string::npos);
  // Leg 2's row: its deliberation used and expansions are '-', like its simulated begin and end.
  bool leg2 = false;
  for (const auto& line : lines_of(first)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.size() == 11 && w[0] == "2") {
      leg2 = true;
      CHECK(w[3] == "-");
      CHECK(w[4] == "-");
      CHECK(w[9] == "-");
      CHECK(w[10] == "-");
    }
  }
  CHECK(leg2);
  // At the end: the error, as courier run prints it.
  CHECK(r.out.find("prediction error", mid) != std::string::npos);
}

TEST_CASE("help lists every command") {
  const Result r = step("help\n");
  for (const char* command :
       {"step", "until", "next", "state", "map", "schedule", "summary", "run", "help", "quit"})
    CHECK(r.out.find(std::string("  ") + command) != std::string::npos);
}

TEST_CASE("quit ends the session with status 0 and ignores what follows") {
  for (const char* word : {"quit", "exit"}) {
    const Result r = step(std::string("step 2\n") + word + "\nstep 5\n");
    CHECK(r.status == 0);
    CHECK(events_of(r.out).size() == 2);
  }
}

TEST_CASE("a bad scenario or a missing command file exits with status 2") {
  const TempFile bad("name: bad\nworld: {width: 8, height: 8}\ndeliveries: 3\nbogus_key: 1\n",
                     "bad.yaml");
  const Result r = step("step\n", {}, bad.str());
  CHECK(r.status == 2);
  CHECK(r.err.find(bad.str()) != std::string::npos);
  CHECK(run_courier({"step", kDefault, "--commands", "/nonexistent/commands.txt"}).status == 2);
  CHECK(run_courier({"step", kDefault, "--scheduler", "nonsense"}).status == 2);
}

TEST_CASE("the binary reads piped stdin without a prompt and exits 0 at end of input and at quit") {
  for (const char* commands : {"step 3\nstate\n", "step 3\nstate\nquit\nstep 9\n"}) {
    CAPTURE(commands);
    const TempFile in(commands);
    const TempFile out("", "out.txt");
    const std::string command = std::string("'") + COURIER_BINARY + "' step '" + kDefault +
                                "' < '" + in.str() + "' > '" + out.str() + "' 2>&1";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    std::ifstream file(out.path);
    const std::string text((std::istreambuf_iterator<char>(file)),
                           std::istreambuf_iterator<char>());
    CHECK(text.find("(courier)") == std::string::npos);
    CHECK(events_of(text).size() == 3);
    CHECK(text.find("\nrobot (") != std::string::npos);
  }
}

TEST_CASE("piped stdin is a script too: its first bad command exits 2 naming stdin and the line") {
  const TempFile in("step\nstep 2\nfly\nstep\n");
  const TempFile out("", "out.txt");
  const TempFile err("", "err.txt");
  const std::string command = std::string("'") + COURIER_BINARY + "' step '" + kDefault + "' < '" +
                              in.str() + "' > '" + out.str() + "' 2> '" + err.str() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(courier::testing::read_file(err.path) ==
        "courier: stdin:3: unknown command 'fly' (try 'help')\n");
  CHECK(events_of(courier::testing::read_file(out.path)).size() == 3);
}

TEST_CASE("the binary exits 2 on a bad scenario") {
  const TempFile bad("name: bad\nworld: {width: -3}\n", "bad.yaml");
  const std::string command =
      std::string("'") + COURIER_BINARY + "' step '" + bad.str() + "' < /dev/null > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}

TEST_CASE("state prints times to 3 decimals, as event lines do, never 17 digits") {
  // After 28 events the clock is 51.8 as a sum of 0.3 s steps: 51.800000000000004.
  std::string commands;
  for (int i = 0; i < 12; ++i) commands += "step 7\nstate\n";
  const Result r = step(commands);
  REQUIRE(r.status == 0);
  int states = 0;
  for (const std::string& line : lines_of(r.out)) {
    if (line.rfind("time ", 0) != 0 && line.rfind("pending events", 0) != 0) continue;
    CAPTURE(line);
    ++states;
    for (std::size_t dot = line.find('.'); dot != std::string::npos;
         dot = line.find('.', dot + 1)) {
      std::size_t digits = 0;
      while (dot + 1 + digits < line.size() && std::isdigit(line[dot + 1 + digits])) ++digits;
      CHECK(digits <= 3);
    }
  }
  CHECK(states == 24);
  CHECK(r.out.find("\ntime 51.800, 28 events executed") != std::string::npos);
}
