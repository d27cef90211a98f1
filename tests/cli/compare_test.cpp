// courier compare and courier calibrate as users run them: the CSV and
// profile they write, the same bytes for any thread count, shards that merge
// into the single-machine result, interrupted runs that resume from their
// journal, plots written whole, and bad arguments refused with status 2.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"
#include "tools/cli/app.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/profile_yaml.hpp"

namespace {

using courier::testing::read_file;
using courier::testing::Result;
using courier::testing::run_courier;

// A scratch folder that removes itself.
struct Scratch {
  courier::testing::ScratchDir scratch{"courier_compare_test"};
  std::filesystem::path dir = scratch.path();
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

const std::vector<std::string> kCompare{"compare",
                                        "--trials",
                                        "6",
                                        "--seed",
                                        "11",
                                        "--schedulers",
                                        "none,plan-first,pr1,pr2,pr1:paper"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

}  // namespace

TEST_CASE("compare writes one CSV row per trial and scheduler, predicted and simulated") {
  Scratch s;
  const Result r = run_courier(with(kCompare, {"--csv", s / "out.csv"}));
  REQUIRE(r.status == 0);
  const auto rows = lines(read_file(s / "out.csv"));
  REQUIRE(rows.size() == 1 + 6 * 5);
  CHECK(rows[0] ==
        "trial,scenario,seed,scheduler,predicted,simulated,predicted_low,predicted_high");
  CHECK(rows[1].rfind("0,standard,11,none,", 0) == 0);
  CHECK(rows[5].rfind("0,standard,11,pr1:paper,", 0) == 0);
  CHECK(rows[30].rfind("5,standard,16,pr1:paper,", 0) == 0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string row = rows[i];
    const auto sim = std::stod(row.substr(row.rfind(',') + 1));
    const std::string rest = row.substr(0, row.rfind(','));
    const auto pred = std::stod(rest.substr(rest.rfind(',') + 1));
    CHECK(sim > 0);
    CHECK(pred > 0);
  }
  CHECK(r.out.find("pr1 vs none") != std::string::npos);
  CHECK(r.out.find("pr2 vs pr1") != std::string::npos);
  CHECK(r.out.find("pr1 vs pr1:paper") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(s / "out.csv.partial"));  // the journal is gone
}

TEST_CASE("compare's leg travel by class of d equals the legs of the runs it simulated") {
  // The classes are the built-in calibration's tertiles of d; the error of a
  // class pools its legs over trials: sum(predicted - simulated) / sum(simulated).
  const std::vector<double> bounds = courier::default_profile_file().spread->class_bounds;
  REQUIRE(bounds.size() == 2);
  const int trials = 4;
  std::vector<double> predicted(3, 0.0), simulated(3, 0.0);
  for (int t = 0; t < trials; ++t) {
    const Result run =
        run_courier({"run", std::string(COURIER_SOURCE_DIR) + "/scenarios/default.yaml", "--seed",
                     std::to_string(20 + t), "--json"});
    REQUIRE(run.status == 0);
    const nlohmann::json j = nlohmann::json::parse(run.out);
    for (const auto& leg : j["simulation"]["legs"]) {
      const double d = leg["distance"];
      const std::size_t c = d <= bounds[0] ? 0 : d <= bounds[1] ? 1 : 2;
      predicted[c] += leg["predicted_end"].get<double>() - leg["predicted_begin"].get<double>();
      simulated[c] += leg["end"].get<double>() - leg["begin"].get<double>();
    }
  }
  const Result r = run_courier(
      {"compare", "--trials", std::to_string(trials), "--seed", "20", "--schedulers", "pr1"});
  REQUIRE(r.status == 0);
  std::string row;
  for (const std::string& l : lines(r.out))
    if (l.rfind("pr1 ", 0) == 0 && l.find("%)") != std::string::npos) row = l;
  REQUIRE_FALSE(row.empty());
  std::istringstream in(row.substr(4));
  for (std::size_t c = 0; c < 3; ++c) {
    double bias = 0;
    std::string absolute;
    in >> bias;  // "+1.2%" reads as 1.2, then "% (...%)"
    in.ignore(1);
    in >> absolute;
    const double expected = 100 * (predicted[c] - simulated[c]) / simulated[c];
    CHECK(std::abs(bias - expected) <= 0.051);  // printed to one decimal
  }
}

TEST_CASE("where tour improvement is slow, pr3 beats pr2: the paired interval is below zero") {
  const std::string slow =
      std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/slow-improvement.yaml";
  const Result r =
      run_courier({"compare", slow, "--trials", "100", "--seed", "1", "--schedulers", "pr2,pr3"});
  REQUIRE(r.status == 0);
  const std::size_t at = r.out.find("pr3 vs pr2");
  REQUIRE(at != std::string::npos);
  const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
  CAPTURE(line);
  CHECK(line.find("better") != std::string::npos);  // mean + half-width < 0
}

namespace {

// The line of `out` that starts with `label` (empty when none).
std::string line_of(const std::string& out, const std::string& label) {
  for (const std::string& l : lines(out))
    if (l.rfind(label, 0) == 0) return l;
  return {};
}

// The numbers of a table row, in order (a '%' or a sign is part of the text).
std::vector<double> numbers_of(const std::string& row) {
  std::vector<double> v;
  std::istringstream in(row);
  for (std::string word; in >> word;) {
    try {
      std::size_t used = 0;
      const double x = std::stod(word, &used);
      if (used > 0) v.push_back(x);
    } catch (const std::exception&) {
    }
  }
  return v;
}

}  // namespace

TEST_CASE(
    "closed loop: pr1-cl finishes before pr1 on standard scenarios, paired, foresees "
    "the rest of the tour better from the halfway arrival, and leaves under 10% of its planning "
    "unused") {
  const Result r = run_courier(
      {"compare", "--trials", "200", "--seed", "1", "--schedulers", "pr1,pr1-cl", "--no-progress"});
  REQUIRE(r.status == 0);
  const std::string pair = line_of(r.out, "pr1-cl vs pr1");
  CAPTURE(pair);
  CHECK(pair.find("better") != std::string::npos);  // mean + half-width < 0
  // The deliberation table: unused share, halfway |error|, halfway bias.
  const auto at = r.out.find("\ndeliberation");
  REQUIRE(at != std::string::npos);
  const std::string table = r.out.substr(at);
  const std::vector<double> open = numbers_of(line_of(table, "pr1 "));
  const std::vector<double> closed = numbers_of(line_of(table, "pr1-cl "));
  REQUIRE(open.size() == 3);
  REQUIRE(closed.size() == 3);
  CHECK(closed[1] < open[1]);
  for (double share : {open[0], closed[0]}) CHECK((share >= 0 && share <= 100));
  // The closed loop sets aside the planning its legs are expected to use; the
  // open loop's allotments leave much of theirs unused (A* completes early).
  CHECK(closed[0] < 10);
  CHECK(open[0] > 30);
}

TEST_CASE(
    "the DP monitor is no worse than the myopic rule, paired, and both are paired with the "
    "closed loop they monitor") {
  const Result r = run_courier({"compare", "--trials", "60", "--seed", "1", "--schedulers",
                                "pr1-cl,pr1-dp,pr1-voc", "--no-progress"});
  REQUIRE(r.status == 0);
  CHECK_FALSE(line_of(r.out, "pr1-dp vs pr1-cl").empty());
  CHECK_FALSE(line_of(r.out, "pr1-voc vs pr1-cl").empty());
  const std::string pair = line_of(r.out, "pr1-voc vs pr1-dp");
  CAPTURE(pair);
  const std::vector<double> v = numbers_of(pair);
  REQUIRE(v.size() >= 2);
  CHECK(v[0] >= 0);  // mean(simulated myopic - simulated DP)
}

TEST_CASE(
    "where tour improvement is slow, pr3-cl beats pr2-cl: the paired interval is below "
    "zero") {
  const std::string slow =
      std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/slow-improvement.yaml";
  const Result r = run_courier(
      {"compare", slow, "--trials", "100", "--seed", "1", "--schedulers", "pr2-cl,pr3-cl"});
  REQUIRE(r.status == 0);
  const std::string line = line_of(r.out, "pr3-cl vs pr2-cl");
  CAPTURE(line);
  CHECK(line.find("better") != std::string::npos);
}

TEST_CASE("pr3-cl decides its prefix's planning as it goes, before tour improvement") {
  const std::string slow =
      std::string(COURIER_SOURCE_DIR) + "/scenarios/examples/slow-improvement.yaml";
  Scratch scratch;
  const std::string trace = scratch / "pr3-cl.jsonl";
  const Result r =
      run_courier({"run", slow, "--scheduler", "pr3-cl", "--seed", "1", "--trace", trace});
  REQUIRE(r.status == 0);
  std::ifstream in(trace);
  std::string line;
  REQUIRE(std::getline(in, line));
  const std::size_t prefix = nlohmann::json::parse(line)["plan"]["prefix"].get<std::size_t>();
  REQUIRE(prefix >= 2);  // the regime where a prefix pays
  int decided = 0;
  double improvement_start = -1;
  std::vector<nlohmann::json> events;
  while (std::getline(in, line)) events.push_back(nlohmann::json::parse(line));
  for (const auto& e : events)
    if (e.value("slice", "") == "tour") improvement_start = e["start"].get<double>();
  REQUIRE(improvement_start > 0);
  for (const auto& e : events)
    if (e.contains("predicted_completion") && e["time"].get<double>() <= improvement_start &&
        e.value("leg", 0) >= 1 && static_cast<std::size_t>(e.value("leg", 0)) <= prefix)
      ++decided;
  CHECK(decided >= static_cast<int>(prefix) - 1);
}

TEST_CASE("closed-loop compare gives the same bytes on 1 and 3 threads") {
  Scratch s;
  const std::vector<std::string> base{
      "compare",      "--trials", "8", "--seed", "5", "--schedulers", "pr1-cl,pr2-cl,pr3-cl",
      "--no-progress"};
  const Result one = run_courier(with(base, {"--threads", "1", "--csv", s / "1.csv"}));
  const Result three = run_courier(with(base, {"--threads", "3", "--csv", s / "3.csv"}));
  REQUIRE(one.status == 0);
  REQUIRE(three.status == 0);
  CHECK(read_file(s / "1.csv") == read_file(s / "3.csv"));
  // The report too, but for the line naming the CSV file.
  auto report = [](const std::string& out) {
    std::string kept;
    for (const std::string& l : lines(out))
      if (l.find(".csv") == std::string::npos) kept += l + "\n";
    return kept;
  };
  CHECK(report(one.out) == report(three.out));
}

TEST_CASE("compare gives the same bytes on 1 and 3 threads") {
  Scratch s;
  const Result one = run_courier(with(kCompare, {"--threads", "1", "--csv", s / "1.csv"}));
  const Result three = run_courier(with(kCompare, {"--threads", "3", "--csv", s / "3.csv"}));
  REQUIRE(one.status == 0);
  REQUIRE(three.status == 0);
  CHECK(read_file(s / "1.csv") == read_file(s / "3.csv"));
  CHECK(lines(one.out).size() == lines(three.out).size());
  CHECK(lines(one.out).front() == lines(three.out).front());
}

TEST_CASE("three compare shards merged equal the single run, byte for byte") {
  Scratch s;
  REQUIRE(run_courier(with(kCompare, {"--csv", s / "single.csv"})).status == 0);
  std::vector<std::string> merge{"--merge"};
  for (int i = 1; i <= 3; ++i) {
    const std::string part = s / ("part" + std::to_string(i));
    const Result r =
        run_courier(with(kCompare, {"--shard", std::to_string(i) + "/3", "--csv", part}));
    REQUIRE(r.status == 0);
    CHECK(r.out.find("wrote shard " + std::to_string(i) + "/3") != std::string::npos);
    merge.push_back(part);
  }
  auto args = with(kCompare, merge);
  args.push_back("--csv");
  args.push_back(s / "merged.csv");
  REQUIRE(run_courier(args).status == 0);
  CHECK(read_file(s / "merged.csv") == read_file(s / "single.csv"));
  // A missing shard is an error, not a smaller result.
  args = with(kCompare, {"--merge", s / "part1", s / "part3", "--csv", s / "bad.csv"});
  const Result missing = run_courier(args);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("in no shard") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(s / "bad.csv"));
  // Shards of another comparison are refused.
  args = {"compare",
          "--trials",
          "6",
          "--seed",
          "12",
          "--schedulers",
          "none,plan-first,pr1,pr2,pr1:paper",
          "--merge",
          s / "part1",
          s / "part2",
          s / "part3"};
  CHECK(run_courier(args).status == 2);
}

TEST_CASE("an interrupted compare resumes from its journal and recomputes nothing it has") {
  Scratch s;
  REQUIRE(run_courier(with(kCompare, {"--csv", s / "full.csv"})).status == 0);
  // What an interrupted run leaves: the journal of the first trials. Made
  // from shard 1 of 2, with one value marked so we can see it was reused.
  REQUIRE(run_courier(with(kCompare, {"--shard", "1/2", "--csv", s / "half"})).status == 0);
  std::string journal = read_file(s / "half");
  journal.replace(journal.find("shard: 1/2"), 10, "shard: 1/1");
  const std::size_t tab = journal.find("\n0\t") + 3;
  const std::size_t space = journal.find(' ', tab);
  const std::string first_value = journal.substr(tab, space - tab);
  journal.replace(tab, space - tab, "12345.5");
  courier::testing::write_file(s / "resumed.csv.partial", journal + "4\tunfinished li");
  const Result r = run_courier(with(kCompare, {"--csv", s / "resumed.csv"}));
  REQUIRE(r.status == 0);
  std::string expected = read_file(s / "full.csv");
  const std::size_t at = expected.find(first_value);
  REQUIRE(at != std::string::npos);
  expected.replace(at, first_value.size(), "12345.5");
  CHECK(read_file(s / "resumed.csv") == expected);  // journaled trials reused, the rest computed
  CHECK_FALSE(std::filesystem::exists(s / "resumed.csv.partial"));
}

TEST_CASE("compare's plots are whole SVG files with their gnuplot scripts") {
  Scratch s;
  const Result r =
      run_courier({"compare", "--trials", "3", "--schedulers", "none,pr1", "--plots", s / "plots"});
  REQUIRE(r.status == 0);
  for (const char* name : {"predicted-vs-simulated", "schedule"}) {
    const std::string svg = read_file(s / (std::string("plots/") + name + ".svg"));
    CHECK(svg.rfind("<?xml", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(read_file(s / (std::string("plots/") + name + ".gp")).find("plot ") != std::string::npos);
  }
  for (const auto& f : std::filesystem::directory_iterator(s.dir / "plots"))
    CHECK(f.path().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("the baselines' predictions use the mean cost of a complete plan") {
  // Before complete_at, plan-first was predicted with the profile's cap
  // (where the slowest legs finish), +430% on standard worlds.
  const Result r =
      run_courier({"compare", "--trials", "30", "--schedulers", "none,plan-first,pr1"});
  REQUIRE(r.status == 0);
  for (const auto& line : lines(r.out)) {
    // The summary table ends at the prediction-quality table.
    if (line.rfind("paired", 0) == 0 || line.rfind("prediction", 0) == 0) break;
    if (line.rfind("plan-first ", 0) != 0 && line.rfind("pr1 ", 0) != 0 &&
        line.rfind("none ", 0) != 0)
      continue;
    const std::size_t percent = line.find('%');
    REQUIRE(percent != std::string::npos);
    const std::size_t start = line.rfind(' ', percent);
    const double bias = std::stod(line.substr(start + 1, percent - start - 1));
    CAPTURE(line);
    CHECK(std::abs(bias) < 8.0);
  }
  CHECK(r.out.find("pr1 vs none") != std::string::npos);
  CHECK(r.out.find("WORSE") == std::string::npos);  // pr1 beats both baselines
}

TEST_CASE("compare refuses bad arguments with status 2 and one line") {
  Scratch s;
  courier::testing::write_file(s / "abstract.yaml",
                               "legs: [3, 4]\nprofile: {a: 1, b: 3, tau_pt: 0.5}\n");
  const std::vector<std::vector<std::string>> bad{
      {"compare", "--schedulers", "pr1,fastest"},
      {"compare", "--schedulers", ""},
      {"compare", "--trials", "0"},
      {"compare", "--shard", "0/2", "--csv", s / "x"},
      {"compare", "--shard", "3/2", "--csv", s / "x"},
      {"compare", "--shard", "1/2"},
      {"compare", "--merge", s / "missing"},
      {"compare", "--expansion-cost", "-1"},
      {"compare", s / "abstract.yaml"},
      {"compare", s / "no-such.yaml"},
  };
  for (const auto& args : bad) {
    const Result r = run_courier(args);
    CAPTURE(args.back());
    CHECK(r.status == 2);
    CHECK(lines(r.err).size() == 1);
  }
}

TEST_CASE("calibrate: same profile for any thread count and for merged shards") {
  Scratch s;
  const std::vector<std::string> base{
      "calibrate", "--legs", "60", "--tour-trials", "4", "--max-locations", "18", "--seed", "3"};
  REQUIRE(run_courier(with(base, {"--threads", "1", "--out", s / "one.yaml"})).status == 0);
  const Result two = run_courier(with(base, {"--threads", "2", "--out", s / "two.yaml"}));
  REQUIRE(two.status == 0);
  CHECK(read_file(s / "one.yaml") == read_file(s / "two.yaml"));
  CHECK(two.out.find("+-") != std::string::npos);  // intervals in the table
  for (int i = 1; i <= 2; ++i)
    REQUIRE(run_courier(with(base, {"--shard", std::to_string(i) + "/2", "--out",
                                    s / ("p" + std::to_string(i))}))
                .status == 0);
  REQUIRE(
      run_courier(with(base, {"--merge", s / "p2", s / "p1", "--out", s / "merged.yaml"})).status ==
      0);
  CHECK(read_file(s / "merged.yaml") == read_file(s / "one.yaml"));
  // The written profile loads, with the mean cost of a complete plan below
  // the cap and the paper's form recorded beside it.
  const courier::ProfileFile file = courier::load_profile_file(s / "one.yaml");
  CHECK(file.profile.has_complete_at());
  CHECK(file.profile.complete_at() > 0);
  CHECK(file.profile.complete_at() < file.profile.breakpoints().back().x);
  REQUIRE(file.paper_form);
  CHECK(file.paper_form->paper_parameters()->a >= 1.0);  // no path is shorter than d
  CHECK(file.kappa.size() == 15);                        // n = 4..18
  // Bad arguments.
  CHECK(run_courier(with(base, {"--min-locations", "20"})).status == 2);
  CHECK(run_courier(with(base, {"--shard", "2/1", "--out", s / "x"})).status == 2);
  CHECK(run_courier(with(base, {"--merge", s / "p1", "--out", s / "x"})).status ==
        2);  // p2 missing
}
