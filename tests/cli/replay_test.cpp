// What a run leaves to look at: the structured trace (a header, one record
// per event with every value in its own field, arrivals, `leg` as the
// event's leg), the replay page of `run --html` and `view`, the per-leg CSV
// of `run --csv`, and the page of `compare --html`. The pages' behaviour in a
// browser is tests/cli/viewer_test.py's; the records' shapes are checked
// against docs/schemas by tests/cli/schema_test.py.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"

namespace {

using courier::testing::read_file;
using courier::testing::Result;
using courier::testing::run_courier;
using nlohmann::json;

const std::string kSource = COURIER_SOURCE_DIR;
const std::string kDefault = kSource + "/scenarios/default.yaml";
const std::string kTourImprovement = kSource + "/scenarios/examples/tour-improvement.yaml";

// A scratch folder that removes itself.
struct TempDir {
  courier::testing::ScratchDir scratch{"courier_replay_test"};
  std::filesystem::path path = scratch.path();
  std::string file(const std::string& name) const { return (path / name).string(); }
};

std::vector<json> lines_of(const std::string& path) {
  std::vector<json> records;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) records.push_back(json::parse(line));
  return records;
}

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, by);) fields.push_back(f);
  return fields;
}

}  // namespace

TEST_CASE("the trace starts with a header and replays the run: legs, arrivals, robot cells") {
  const TempDir dir;
  const std::string trace = dir.file("run.jsonl");
  const Result r = run_courier({"run", kDefault, "--trace", trace, "--json"});
  REQUIRE(r.status == 0);
  const json run = json::parse(r.out);
  const std::vector<json> records = lines_of(trace);
  REQUIRE(records.size() > 2);

  // The header: what the contract names, and the world itself.
  const json& h = records.front();
  CHECK_FALSE(h.contains("event"));
  CHECK(h["scenario"] == "default");
  CHECK(h["seed"] == 1);
  CHECK(h["scheduler"] == "pr1");
  CHECK(h["width"] == 64);
  CHECK(h["height"] == 64);
  REQUIRE(h["grid"].size() == 64);
  for (const json& row : h["grid"]) CHECK(row.get<std::string>().size() == 64);
  CHECK(h["plan"]["predicted_completion"] == run["predicted_completion"]);
  CHECK(h["deliveries"].size() == 12);

  // Events: every value typed; `leg` is the event's own; arrivals follow the
  // move that ends a leg, with its event number.
  const json& legs = run["simulation"]["legs"];
  json robot = h["start"];
  std::map<int, int> planned_slices, departures, arrivals;
  std::uint64_t last_event = 0;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const json& e = records[i];
    CAPTURE(e.dump());
    const std::string kind = e["kind"];
    const int leg = e["leg"];
    CHECK(e["event"].get<std::uint64_t>() >= last_event);
    last_event = e["event"];
    if (kind == "slice_end" && e["slice"] == "path") {
      ++planned_slices[leg];
      const json& l = legs[static_cast<std::size_t>(leg - 1)];
      CHECK(e["expansions"] == l["expansions"]);
      CHECK(e["path_complete"] == l["path_complete"]);
      CHECK(e["used"].get<double>() == doctest::Approx(l["realised_deliberation"].get<double>()));
      CHECK(e["start"].get<double>() + e["used"].get<double>() ==
            doctest::Approx(e["time"].get<double>()));
      CHECK(e["scheduled"].is_number());
    } else if (kind == "depart") {
      ++departures[leg];
      const json& l = legs[static_cast<std::size_t>(leg - 1)];
      CHECK(e["time"] == l["begin"]);
      CHECK(e["to"] == l["to"]);
      CHECK(e["path"].size() == e["path_cells"].get<std::size_t>() + 1);
      CHECK(e["path"][0] == e["robot"]);
    } else if (kind == "move") {
      CHECK(std::abs(e["robot"][0].get<int>() - robot[0].get<int>()) +
                std::abs(e["robot"][1].get<int>() - robot[1].get<int>()) ==
            1);
      CHECK(e["along_plan"].is_boolean());
    } else if (kind == "arrival") {
      ++arrivals[leg];
      const json& l = legs[static_cast<std::size_t>(leg - 1)];
      REQUIRE(records[i - 1]["kind"] == "move");
      CHECK(records[i - 1]["event"] == e["event"]);
      CHECK(e["robot"] == l["to"]);
      CHECK(e["time"] == l["end"]);
      CHECK(e["planned_cells"] == l["planned_cells"]);
      CHECK(e["fallback_cells"] == l["fallback_cells"]);
    } else {
      FAIL("unknown kind " << kind);
    }
    if (kind != "move") CHECK(e["robot"] == robot);  // only moves move the robot
    robot = e["robot"];
  }
  for (int leg = 1; leg <= 12; ++leg) {
    CAPTURE(leg);
    CHECK(planned_slices[leg] == 1);
    CHECK(departures[leg] == 1);
    CHECK(arrivals[leg] == 1);
  }
  CHECK(last_event == run["simulation"]["events"]);
}

TEST_CASE("tour improvement's slice belongs to no leg and records its exchanges") {
  const TempDir dir;
  const std::string trace = dir.file("pr2.jsonl");
  REQUIRE(run_courier({"run", kTourImprovement, "--trace", trace, "--json"}).status == 0);
  int tours = 0;
  for (const json& e : lines_of(trace))
    if (e.value("slice", "") == "tour") {
      ++tours;
      CHECK(e["leg"] == 0);
      CHECK(e["exchanges"].get<int>() >= 0);
      CHECK_FALSE(e.contains("expansions"));
    }
  CHECK(tours == 1);
}

TEST_CASE("run --html and view of its trace write the same self-contained page") {
  const TempDir dir;
  const std::string trace = dir.file("run.jsonl"), direct = dir.file("run.html"),
                    viewed = dir.file("view.html");
  REQUIRE(run_courier({"run", kDefault, "--trace", trace, "--html", direct}).status == 0);
  const Result v = run_courier({"view", trace, "--out", viewed});
  REQUIRE_MESSAGE(v.status == 0, v.err);
  const std::string page = read_file(direct);
  CHECK(page == read_file(viewed));
  CHECK(page.rfind("<!doctype html>", 0) == 0);
  // Nothing fetched: no URL a browser would load.
  for (const char* remote : {"http://", "https://", "src=\"//", "href=\"//", "@import"})
    CHECK(page.find(remote) == std::string::npos);
  CHECK(page.find("/*COURIER_DATA*/") == std::string::npos);
  CHECK(page.find("\"scenario\":\"default\"") != std::string::npos);
}

TEST_CASE("view refuses what is not a trace, naming the file and line") {
  const TempDir dir;
  const std::string trace = dir.file("run.jsonl");
  REQUIRE(run_courier({"run", kDefault, "--trace", trace}).status == 0);
  const std::string good = read_file(trace);
  const auto second_line = good.find('\n') + 1;
  const auto write = [&](const std::string& name, const std::string& text) {
    courier::testing::write_file(dir.file(name), text);
    return dir.file(name);
  };
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases{
      {"empty.jsonl", "", "the trace is empty"},
      // A scenario, say: what view expects, not a JSON parser's message.
      {"scenario.yaml", read_file(kDefault),
       ":1: expected a trace written by `courier run SCENARIO --trace FILE.jsonl`, but its first "
       "line is not JSON; for a scenario's page run `courier run "},
      {"numbers.jsonl", "[1, 2]\n", ":1: expected a trace written by `courier run"},
      {"events-only.jsonl", good.substr(second_line),
       ":1: the first line must be the trace's header"},
      {"broken.jsonl", good.substr(0, second_line) + "{\"event\": 1, \"time\":\n", ":2:"},
      {"no-kind.jsonl",
       good.substr(0, second_line) + "{\"event\":1,\"time\":0,\"leg\":1,\"robot\":[0,0]}\n",
       ":2: missing 'kind'"},
      {"off-grid.jsonl",
       good.substr(0, second_line) +
           "{\"event\":1,\"time\":0,\"kind\":\"move\",\"leg\":1,\"robot\":[64,0],"
           "\"along_plan\":true}\n",
       ":2: 'robot' must be a cell [x, y] of the 64 x 64 world"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const std::string path = write(c.name, c.text);
    const Result r = run_courier({"view", path, "--out", dir.file("out.html")});
    CHECK(r.status == 2);
    CHECK(r.err.find(path) != std::string::npos);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir.file("out.html")));
  }
  const Result missing =
      run_courier({"view", dir.file("absent.jsonl"), "--out", dir.file("o.html")});
  CHECK(missing.status == 2);
  CHECK(missing.err.find("absent.jsonl") != std::string::npos);
}

TEST_CASE("an unwritable --html, --csv or view --out is refused before any work") {
  const TempDir dir;
  const std::string nowhere = dir.file("no-such-folder/page.html");
  const std::vector<std::vector<std::string>> commands{
      {"run", kDefault, "--html", nowhere},
      {"run", kDefault, "--csv", nowhere},
      {"view", dir.file("absent.jsonl"), "--out", nowhere},
      {"compare", "--trials", "2", "--no-progress", "--html", nowhere}};
  for (const auto& args : commands) {
    CAPTURE(args[0] + " " + args[args.size() - 2]);
    const Result r = run_courier(args);
    CHECK(r.status == 2);
    CHECK(r.err.find(args[args.size() - 2]) != std::string::npos);
    CHECK(r.err.find(nowhere) != std::string::npos);
    CHECK(r.out.empty());  // nothing ran
  }
}

TEST_CASE("run --csv writes the per-leg table with the values of --json") {
  const TempDir dir;
  const std::string csv = dir.file("legs.csv");
  const Result r = run_courier({"run", kDefault, "--json", "--csv", csv});
  REQUIRE(r.status == 0);
  const json legs = json::parse(r.out)["simulation"]["legs"];
  std::istringstream in(read_file(csv));
  std::string header;
  std::getline(in, header);
  CHECK(header ==
        "leg,from_x,from_y,to_x,to_y,distance,scheduled_deliberation,realised_deliberation,"
        "expansions,path_complete,planned_cells,fallback_cells,predicted_begin,predicted_end,"
        "begin,end");
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    CAPTURE(line);
    const auto f = split(line, ',');
    REQUIRE(f.size() == 16);
    REQUIRE(rows < legs.size());
    const json& l = legs[rows];
    CHECK(std::stoul(f[0]) == rows + 1);
    CHECK(std::stoi(f[1]) == l["from"][0]);
    CHECK(std::stoi(f[4]) == l["to"][1]);
    CHECK(std::stoi(f[5]) == l["distance"]);
    CHECK(std::stod(f[6]) == l["scheduled_deliberation"].get<double>());
    CHECK(std::stod(f[7]) == l["realised_deliberation"].get<double>());
    CHECK(std::stoul(f[8]) == l["expansions"]);
    CHECK((f[9] == "1") == l["path_complete"].get<bool>());
    CHECK(std::stoi(f[10]) == l["planned_cells"]);
    CHECK(std::stoi(f[11]) == l["fallback_cells"]);
    CHECK(std::stod(f[12]) == l["predicted_begin"].get<double>());
    CHECK(std::stod(f[15]) == l["end"].get<double>());
  }
  CHECK(rows == legs.size());
  // A leg planned until complete says so.
  REQUIRE(run_courier({"run", kDefault, "--scheduler", "plan-first", "--csv", csv}).status == 0);
  CHECK(read_file(csv).find(",until complete,") != std::string::npos);
}

TEST_CASE("compare --html writes the scatter's data and the summary for every scheduler") {
  const TempDir dir;
  const std::string page = dir.file("compare.html");
  const Result r = run_courier({"compare", "--trials", "3", "--schedulers", "plan-first,greedy,pr1",
                                "--no-progress", "--html", page});
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string html = read_file(page);
  const auto from = html.find("<script type=\"application/json\" id=\"data\">");
  REQUIRE(from != std::string::npos);
  const auto start = html.find('>', from) + 1;
  const json data = json::parse(html.substr(start, html.find("</script>", start) - start));
  REQUIRE(data["schedulers"].size() == 3);
  CHECK(data["trials"].size() == 3);
  for (const json& s : data["schedulers"]) {
    CHECK(s["predicted"].size() == 3);
    CHECK(s["simulated"].size() == 3);
  }
  CHECK(data["schedulers"][0]["label"] == "plan-first");
  CHECK_FALSE(data["pairs"].empty());
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
}
