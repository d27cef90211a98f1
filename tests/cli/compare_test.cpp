// courier compare and courier calibrate as users run them: the CSV and
// profile they write, the same bytes for any thread count, shards that merge
// into the single-machine result, interrupted runs that resume from their
// journal, plots written whole, and bad arguments refused with status 2.
#include <doctest/doctest.h>

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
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
#include "tools/cli/app.hpp"
#include "tools/experiments/comparison.hpp"
#include "tools/experiments/comparison_breakdown.hpp"
#include "tools/experiments/comparison_sweep.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scenario.hpp"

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

// The fields of a CSV row (compare's fields hold no commas).
std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> v;
  std::istringstream in(row);
  for (std::string f; std::getline(in, f, ',');) v.push_back(f);
  if (!row.empty() && row.back() == ',') v.emplace_back();
  return v;
}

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
        "trial,scenario,seed,scheduler,predicted,simulated,predicted_low,predicted_high,"
        "planning_used,expansions,fallback_cells,tour_given,tour_driven,profile");
  CHECK(rows[1].rfind("0,standard,11,none,", 0) == 0);
  CHECK(rows[5].rfind("0,standard,11,pr1:paper,", 0) == 0);
  CHECK(rows[30].rfind("5,standard,16,pr1:paper,", 0) == 0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> row = fields(rows[i]);
    REQUIRE(row.size() == 14);
    CHECK(std::stod(row[4]) > 0);  // predicted
    CHECK(std::stod(row[5]) > 0);  // simulated
    CHECK(row[13] == (row[3] == "pr1:paper" ? "paper" : "built-in"));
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

namespace {

// Rows of a compare CSV by scheduler, each row's fields.
std::map<std::string, std::vector<std::vector<std::string>>> rows_by_scheduler(
    const std::string& csv) {
  std::map<std::string, std::vector<std::vector<std::string>>> rows;
  const std::vector<std::string> all = lines(csv);
  for (std::size_t i = 1; i < all.size(); ++i) {
    std::vector<std::string> f = fields(all[i]);
    rows[f[3]].push_back(std::move(f));
  }
  return rows;
}

// The lines of the report's paired table (after its header).
std::vector<std::string> pair_lines(const std::string& report) {
  std::vector<std::string> out;
  bool in = false;
  for (const std::string& l : lines(report)) {
    if (l.rfind("paired (simulated)", 0) == 0) {
      in = true;
    } else if (in && l.find(" vs ") != std::string::npos) {
      out.push_back(l);
    } else if (in) {
      break;
    }
  }
  return out;
}

}  // namespace

TEST_CASE(
    "--pairs pairs what it names, `all` every unordered pair, and the default adds each vs "
    "the first") {
  Scratch s;
  const std::vector<std::string> base{"compare",      "--trials",      "5", "--seed", "3",
                                      "--schedulers", "pr1,pr2,pr1-cl"};
  // Named: exactly that pair, with the mean difference of the trials' CSV.
  const Result named = run_courier(with(base, {"--pairs", "pr1-cl:pr2", "--csv", s / "t.csv"}));
  REQUIRE(named.status == 0);
  const std::vector<std::string> one = pair_lines(named.out);
  REQUIRE(one.size() == 1);
  CHECK(one[0].rfind("pr1-cl vs pr2 ", 0) == 0);
  auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  double sum = 0;
  for (std::size_t t = 0; t < 5; ++t)
    sum += std::stod(rows["pr1-cl"][t][5]) - std::stod(rows["pr2"][t][5]);
  const double printed = std::stod(one[0].substr(std::string("pr1-cl vs pr2").size()));
  CHECK(std::abs(printed - sum / 5) <= 0.05 + 1e-9);
  // All: the three unordered pairs, each later one against each earlier one.
  const std::vector<std::string> all = pair_lines(run_courier(with(base, {"--pairs", "all"})).out);
  REQUIRE(all.size() == 3);
  CHECK(all[0].rfind("pr2 vs pr1 ", 0) == 0);
  CHECK(all[1].rfind("pr1-cl vs pr1 ", 0) == 0);
  CHECK(all[2].rfind("pr1-cl vs pr2 ", 0) == 0);
  // A pair named twice is printed once; both directions are two pairs.
  CHECK(pair_lines(run_courier(with(base, {"--pairs", "pr2:pr1,pr2:pr1,pr1:pr2"})).out).size() ==
        2);
  // Default: the rules' pairs (pr2 vs pr1, pr1-cl vs pr1), nothing else
  // here; with pr2 first, pr1-cl is paired with it too.
  CHECK(pair_lines(run_courier(base).out).size() == 2);
  const std::vector<std::string> first =
      pair_lines(run_courier({"compare", "--trials", "3", "--schedulers", "pr2,pr1-cl"}).out);
  REQUIRE(first.size() == 1);
  CHECK(first[0].rfind("pr1-cl vs pr2 ", 0) == 0);
  // One scheduler: nothing paired, and no table header without rows.
  const Result alone = run_courier({"compare", "--trials", "3", "--schedulers", "pr1"});
  REQUIRE(alone.status == 0);
  CHECK(alone.out.find("paired") == std::string::npos);
}

TEST_CASE(
    "schedulers that simulate alike on every trial are reported identical; tour order is "
    "noted") {
  // greedy simulates exactly as plan-first (docs/results.md).
  const Result same =
      run_courier({"compare", "--trials", "4", "--schedulers", "plan-first,greedy"});
  REQUIRE(same.status == 0);
  const std::vector<std::string> pairs = pair_lines(same.out);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].rfind("greedy vs plan-first ", 0) == 0);
  CHECK(pairs[0].find("identical on every trial") != std::string::npos);
  CHECK(pairs[0].find("no worse") == std::string::npos);
  CHECK(same.out.find("note:") == std::string::npos);  // both keep the order given
  const Result order = run_courier({"compare", "--trials", "4", "--schedulers", "pr1,pr2"});
  REQUIRE(order.status == 0);
  CHECK(order.out.find("note: pr2 improves the tour order, pr1 keeps it; the difference "
                       "includes tour ordering") != std::string::npos);
}

TEST_CASE("bad --pairs is refused with status 2, one line naming --pairs") {
  for (const std::string bad :
       {"pr1:pr3", "pr1:fastest", "pr1", "pr1:", ":pr2", "pr1:pr1", "pr1:pr2,", "pr1:pr2:pr1-cl"}) {
    const Result r =
        run_courier({"compare", "--trials", "2", "--schedulers", "pr1,pr2", "--pairs", bad});
    CAPTURE(bad);
    CHECK(r.status == 2);
    CHECK(lines(r.err).size() == 1);
    CHECK(r.err.find("--pairs") != std::string::npos);
  }
  CHECK(run_courier({"compare", "--trials", "2", "--schedulers", "pr1", "--pairs", "all"}).status ==
        2);
  // A :paper label is one scheduler.
  CHECK(run_courier({"compare", "--trials", "2", "--schedulers", "pr1,pr1:paper", "--pairs",
                     "pr1:paper:pr1"})
            .status == 0);
}

TEST_CASE("skill: per-trial error over that of predicting the mean, by hand") {
  // Simulated 100, 200, 300 (mean 200). Scheduler a predicts 110, 180, 300:
  // per-trial error (0.1 + 0.1 + 0) / 3; the mean's (1 + 0 + 1/3) / 3;
  // skill = 0.2 / (4/3) = 0.15. Scheduler b predicts the mean: skill 1.
  courier::ComparisonSetup setup;
  setup.templates.push_back(courier::standard_scenario());
  setup.trials = 3;
  setup.schedulers = {courier::parse_scheduler_spec("pr1"), courier::parse_scheduler_spec("pr2")};
  const double sim[] = {100, 200, 300}, pred_a[] = {110, 180, 300};
  std::vector<std::string> records;
  for (int t = 0; t < 3; ++t) {
    std::string record;
    for (const double p : {pred_a[t], 200.0}) {
      record += fmt::format("{}{} {} {} {}", record.empty() ? "" : " ", p, sim[t], p, p);
      for (int i = 4; i < 26; ++i) record += " 0";
    }
    records.push_back(record);
  }
  const courier::ComparisonResult r = courier::summarise(setup, records);
  REQUIRE(r.summaries[0].skill);
  CHECK(*r.summaries[0].skill == doctest::Approx(0.15).epsilon(1e-12));
  REQUIRE(r.summaries[1].skill);
  CHECK(*r.summaries[1].skill == doctest::Approx(1.0).epsilon(1e-12));
  // Every trial alike: the mean predicts exactly, and skill is undefined.
  std::string alike;
  for (int k = 0; k < 2; ++k) {
    alike += std::string(k ? " " : "") + "110 100 110 110";
    for (int i = 4; i < 26; ++i) alike += " 0";
  }
  const courier::ComparisonResult flat = courier::summarise(setup, {alike, alike, alike});
  CHECK_FALSE(flat.summaries[0].skill);
}

TEST_CASE("compare's per-trial metrics are those of the run of that trial") {
  Scratch s;
  REQUIRE(run_courier({"compare", "--trials", "3", "--seed", "5", "--schedulers", "pr1,pr2",
                       "--csv", s / "t.csv"})
              .status == 0);
  auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  courier::testing::write_file(s / "standard.yaml",
                               "world: {width: 64, height: 64, obstacle_density: 0.2}\n"
                               "deliveries: 12\n");
  double given = 0, driven = 0;
  for (const std::string scheduler : {"pr1", "pr2"}) {
    for (std::size_t t = 0; t < 3; ++t) {
      const std::vector<std::string>& row = rows[scheduler][t];
      CAPTURE(scheduler);
      CAPTURE(t);
      const Result run = run_courier(
          {"run", s / "standard.yaml", "--json", "--seed", row[2], "--scheduler", scheduler});
      REQUIRE(run.status == 0);
      const auto j = nlohmann::json::parse(run.out);
      CHECK(j["simulated_completion"].get<double>() == doctest::Approx(std::stod(row[5])));
      double used = 0, expansions = 0, fallback = 0, distance = 0;
      for (const auto& leg : j["simulation"]["legs"]) {
        used += leg["realised_deliberation"].get<double>();
        expansions += leg["expansions"].get<double>();
        fallback += leg["fallback_cells"].get<double>();
        distance += leg["distance"].get<double>();
      }
      CHECK(std::stod(row[8]) == doctest::Approx(used));
      CHECK(std::stod(row[9]) == expansions);
      CHECK(std::stod(row[10]) == fallback);
      CHECK(std::stod(row[12]) == distance);
      if (scheduler == "pr1") CHECK(row[11] == row[12]);  // the order given
      given += std::stod(row[11]);
      driven += scheduler == "pr2" ? std::stod(row[12]) : 0;
    }
  }
  // 2-opt shortens the random order.
  double pr1_given = 0;
  for (const auto& row : rows["pr1"]) pr1_given += std::stod(row[11]);
  CHECK(driven < pr1_given);
  CHECK(given == 2 * pr1_given);  // both schedulers start from the same order
}

TEST_CASE("--set on run, plan and compare: the same bytes as the file edited") {
  Scratch s;
  courier::testing::write_file(s / "a.yaml",
                               "name: same\nseed: 2\nworld: {width: 32, height: 32, "
                               "obstacle_density: 0.1}\ndeliveries: 6\n");
  courier::testing::write_file(s / "b.yaml",
                               "name: same\nseed: 2\nworld: {width: 32, height: 32, "
                               "obstacle_density: 0.25}\ndeliveries: 4\n");
  // run: a top-level and a nested key reach the run.
  const Result run = run_courier({"run", s / "a.yaml", "--json", "--set", "deliveries=4", "--set",
                                  "world.obstacle_density=0.25"});
  REQUIRE(run.status == 0);
  CHECK(nlohmann::json::parse(run.out)["simulation"]["legs"].size() == 4);
  CHECK(run.out == run_courier({"run", s / "b.yaml", "--json"}).out);
  const Result seeded = run_courier({"run", s / "a.yaml", "--json", "--set", "seed=7"});
  REQUIRE(seeded.status == 0);
  CHECK(nlohmann::json::parse(seeded.out)["simulation"]["seed"] == 7);
  // plan
  const Result plan = run_courier({"plan", s / "a.yaml", "--json", "--set", "deliveries=3"});
  REQUIRE(plan.status == 0);
  CHECK(nlohmann::json::parse(plan.out)["legs"].size() == 3);
  // compare: --set before the file too; the CSV byte for byte.
  REQUIRE(
      run_courier({"compare", "--trials", "4", "--schedulers", "pr1,pr2", "--set", "deliveries=4",
                   "--set", "world.obstacle_density=0.25", s / "a.yaml", "--csv", s / "set.csv"})
          .status == 0);
  REQUIRE(run_courier({"compare", s / "b.yaml", "--trials", "4", "--schedulers", "pr1,pr2", "--csv",
                       s / "edited.csv"})
              .status == 0);
  CHECK(read_file(s / "set.csv") == read_file(s / "edited.csv"));
  CHECK(lines(read_file(s / "set.csv")).size() == 1 + 4 * 2);
}

TEST_CASE("a --set the scenario format does not know, or a malformed one, exits 2 naming it") {
  Scratch s;
  courier::testing::write_file(s / "a.yaml",
                               "world: {width: 16, height: 16, obstacle_density: 0}\n"
                               "deliveries: 3\n");
  const std::vector<std::vector<std::string>> bad{
      {"run", s / "a.yaml", "--set", "world.widht=8"},
      {"plan", s / "a.yaml", "--set", "speed=2"},
      {"step", s / "a.yaml", "--set", "deliveries=[1,"},
      {"compare", s / "a.yaml", "--trials", "2", "--set", "deliveries"},
      {"compare", "--trials", "2", "--set", "deliveries=3"},  // the standard scenario: no file
  };
  for (const auto& args : bad) {
    const Result r = run_courier(args);
    CAPTURE(args.back());
    CHECK(r.status == 2);
    CHECK(lines(r.err).size() == 1);
    CHECK(r.err.find("--set") != std::string::npos);
    if (args.back().find('=') != std::string::npos && args.front() != "compare")
      CHECK(r.err.find(args.back()) != std::string::npos);
  }
}

TEST_CASE("--sweep values: a range to its end, with the inputs' decimals, or a list") {
  CHECK(courier::parse_sweep("world.obstacle_density=0.1:0.3:0.1").values ==
        std::vector<std::string>{"0.1", "0.2", "0.3"});
  CHECK(courier::parse_sweep("deliveries=4:10:3").values ==
        std::vector<std::string>{"4", "7", "10"});
  CHECK(courier::parse_sweep("deliveries=4:9:3").values == std::vector<std::string>{"4", "7"});
  const courier::ComparisonSweep list = courier::parse_sweep("scheduler=pr1,pr2");
  CHECK(list.key == "scheduler");
  CHECK(list.values == std::vector<std::string>{"pr1", "pr2"});
  CHECK(list.setting(1) == "scheduler=pr2");
  CHECK(courier::sweep_point_file("out/t.csv", list, 0) == "out/t.scheduler=pr1.csv");
  for (const char* bad :
       {"deliveries", "=1,2", "deliveries=", "deliveries=1,,2", "deliveries=a:5:1",
        "deliveries=5:1:1", "deliveries=1:5:0", "deliveries=1:5000:1"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(courier::parse_sweep(bad), std::invalid_argument);
  }
}

TEST_CASE("a sweep's points are the comparisons with --set, byte for byte") {
  Scratch s;
  courier::testing::write_file(s / "a.yaml",
                               "name: same\nseed: 2\nworld: {width: 32, height: 32, "
                               "obstacle_density: 0.1}\ndeliveries: 6\n");
  const std::vector<std::string> base{"compare",      s / "a.yaml", "--trials", "3",
                                      "--schedulers", "pr1,pr2",    "--set",    "seed=4"};
  const Result sweep = run_courier(
      with(base, {"--sweep", "deliveries=3:5:1", "--csv", s / "t.csv", "--plots", s / "plots"}));
  REQUIRE(sweep.status == 0);
  for (const std::string v : {"3", "4", "5"}) {
    CAPTURE(v);
    const Result point =
        run_courier(with(base, {"--set", "deliveries=" + v, "--csv", s / ("p" + v + ".csv")}));
    REQUIRE(point.status == 0);
    CHECK(read_file(s / ("t.deliveries=" + v + ".csv")) == read_file(s / ("p" + v + ".csv")));
    CHECK(lines(read_file(s / ("p" + v + ".csv"))).size() == 1 + 3 * 2);
    // The point's report is the comparison's, up to the files it names.
    const std::string report = point.out.substr(0, point.out.find("wrote "));
    const std::string header = "== deliveries=" + v + " ==\n";
    REQUIRE(sweep.out.find(header) != std::string::npos);
    CHECK(sweep.out.compare(sweep.out.find(header) + header.size(), report.size(), report) == 0);
    CHECK(std::filesystem::exists(s / ("plots/deliveries=" + v + "/predicted-vs-simulated.svg")));
  }
  CHECK(sweep.out.find("sweep over deliveries (3 points") != std::string::npos);
  CHECK(std::filesystem::exists(s / "plots/sweep.svg"));
  CHECK(std::filesystem::exists(s / "plots/sweep.gp"));
  // Bad sweeps are usage errors.
  for (const std::vector<std::string>& more :
       {std::vector<std::string>{"--sweep", "deliveries=1:5:0"},
        std::vector<std::string>{"--sweep", "deliveries=3,4", "--shard", "1/2", "--csv",
                                 s / "x.csv"}}) {
    const Result r = run_courier(with(base, more));
    CHECK(r.status == 2);
    CHECK(r.err.find("--sweep") != std::string::npos);
  }
}

TEST_CASE("the CSV's profile column names the auto calibration's cache entry") {
  Scratch s;
  courier::testing::write_file(s / "small.yaml",
                               "world: {width: 12, height: 12, obstacle_density: 0.1}\n"
                               "deliveries: 3\n");
  const std::string cache = s / "cache";
  const char* const was = std::getenv("COURIER_CACHE_DIR");
  const std::string before = was != nullptr ? was : "";
  ::setenv("COURIER_CACHE_DIR", cache.c_str(), 1);  // this test's own cache
  const Result r = run_courier({"compare", s / "small.yaml", "--trials", "2", "--schedulers",
                                "pr1,pr1:paper", "--csv", s / "t.csv"});
  if (was != nullptr)
    ::setenv("COURIER_CACHE_DIR", before.c_str(), 1);
  else
    ::unsetenv("COURIER_CACHE_DIR");
  REQUIRE(r.status == 0);
  const auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  const std::string profile = rows.at("pr1").at(0).at(13);
  REQUIRE(profile.rfind("auto:", 0) == 0);
  CHECK(profile.size() == 5 + 32);
  CHECK(std::filesystem::exists(cache + "/" + profile.substr(5) + ".yaml"));
  CHECK(rows.at("pr1:paper").at(0).at(13) == "paper");
}

// ---- the researcher's workbench: plots, the breakdown per scenario, .scen deliveries ----

namespace {

// The rows of an inline gnuplot data block `$name << EOD ... EOD` in a script.
std::vector<std::vector<double>> data_rows(const std::string& script, const std::string& name) {
  std::vector<std::vector<double>> rows;
  const std::size_t at = script.find("$" + name + " << EOD\n");
  REQUIRE(at != std::string::npos);
  std::istringstream in(script.substr(script.find('\n', at) + 1));
  for (std::string line; std::getline(in, line) && line != "EOD";) {
    std::istringstream numbers(line);
    std::vector<double> row;
    for (double v = 0; numbers >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE(
    "compare's plots: interval bars per trial, identical schedulers one series, box plots "
    "and CDFs of the CSV's completions") {
  Scratch s;
  const Result r = run_courier({"compare", "--trials", "4", "--seed", "3", "--schedulers",
                                "plan-first,greedy,pr1,pr2", "--csv", s / "t.csv", "--plots",
                                s / "plots", "--threads", "1", "--no-progress"});
  REQUIRE(r.status == 0);
  auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  const std::string scatter = read_file(s / "plots/predicted-vs-simulated.gp");
  // plan-first and greedy simulate the same on every trial: one series, named for both.
  CHECK(scatter.find("plan-first = greedy (bias") != std::string::npos);
  CHECK(count_of(scatter, " << EOD\n") == 3);
  // pr1's series: each trial's simulated, predicted and 90% interval, as the CSV has them.
  const auto pr1 = data_rows(scatter, "s1");
  REQUIRE(pr1.size() == 4);
  for (std::size_t t = 0; t < 4; ++t) {
    CAPTURE(t);
    for (std::size_t c = 0; c < 4; ++c)
      CHECK(pr1[t][c] == doctest::Approx(std::stod(rows["pr1"][t][std::array{5, 4, 6, 7}[c]])));
    CHECK(pr1[t][2] < pr1[t][3]);  // the built-in profile measured a spread
  }
  CHECK(count_of(scatter, "with yerrorbars") == 3);  // every series has a measured spread
  // Distinct markers for distinct series.
  std::vector<std::string> markers;
  for (std::size_t at = scatter.find("with points pt "); at != std::string::npos;
       at = scatter.find("with points pt ", at + 1))
    markers.push_back(scatter.substr(at + 15, scatter.find(' ', at + 15) - at - 15));
  REQUIRE(markers.size() == 3);
  CHECK(markers[0] != markers[1]);
  CHECK(markers[1] != markers[2]);
  CHECK(markers[0] != markers[2]);
  // The box plot's and the CDF's data are each series' simulated completions.
  const std::string box = read_file(s / "plots/completion-boxplot.gp");
  const std::string cdf = read_file(s / "plots/completion-cdf.gp");
  CHECK(box.find("'plan-first = greedy' 1") != std::string::npos);
  const auto pr2_box = data_rows(box, "b2");
  const auto pr2_cdf = data_rows(cdf, "c2");
  std::vector<double> pr2;
  for (const auto& row : rows["pr2"]) pr2.push_back(std::stod(row[5]));
  std::sort(pr2.begin(), pr2.end());
  REQUIRE(pr2_box.size() == 4);
  REQUIRE(pr2_cdf.size() == 5);  // from 0 at the first completion, then a step per trial
  CHECK(pr2_cdf[0][1] == 0);
  for (std::size_t t = 0; t < 4; ++t) {
    CHECK(pr2_cdf[t + 1][0] == doctest::Approx(pr2[t]));
    CHECK(pr2_cdf[t + 1][1] == doctest::Approx((t + 1) / 4.0));
    CHECK(std::count_if(pr2_box.begin(), pr2_box.end(),
                        [&](const auto& b) { return b[0] == doctest::Approx(pr2[t]); }) >= 1);
  }
  for (const char* name : {"completion-boxplot.svg", "completion-cdf.svg", "schedule.svg"})
    CHECK(read_file(s / (std::string("plots/") + name)).find("</svg>") != std::string::npos);
}

TEST_CASE("--plot-trial and --plot-scheduler choose schedule.svg's run; out of range is refused") {
  Scratch s;
  const std::vector<std::string> base{"compare", "--trials",     "3",       "--seed",
                                      "7",       "--schedulers", "pr1,pr2", "--threads",
                                      "1",       "--no-progress"};
  REQUIRE(run_courier(with(base, {"--plots", s / "a", "--plot-trial", "2", "--plot-scheduler",
                                  "pr2", "--csv", s / "t.csv"}))
              .status == 0);
  const auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  const std::string gantt = read_file(s / "a/schedule.gp");
  CHECK(gantt.find(fmt::format("pr2, trial 2 (seed 9): predicted {:.1f} s, simulated {:.1f} s",
                               std::stod(rows.at("pr2")[2][4]), std::stod(rows.at("pr2")[2][5]))) !=
        std::string::npos);
  const Result far = run_courier(with(base, {"--plots", s / "b", "--plot-trial", "3"}));
  CHECK(far.status == 2);
  CHECK(far.err.find("--plot-trial: trial 3 of 3") != std::string::npos);
  const Result other = run_courier(with(base, {"--plots", s / "c", "--plot-scheduler", "pr3"}));
  CHECK(other.status == 2);
  CHECK(other.err.find("--plot-scheduler: pr3 is not in --schedulers") != std::string::npos);
}

TEST_CASE("the breakdown per scenario: each template's rows equal that template compared alone") {
  Scratch s;
  courier::testing::write_file(s / "open.yaml",
                               "world: {width: 24, height: 24, obstacle_density: 0.05}\n"
                               "deliveries: 5\n");
  courier::testing::write_file(s / "dense.yaml",
                               "world: {width: 24, height: 24, obstacle_density: 0.3}\n"
                               "deliveries: 5\n");
  const std::vector<std::string> base{
      "--trials", "5", "--seed", "2", "--schedulers", "pr1,pr2", "--threads", "1", "--no-progress"};
  const Result both = run_courier(with({"compare", s / "open.yaml", s / "dense.yaml"},
                                       with(base, {"--per-scenario", s / "both.csv"})));
  REQUIRE(both.status == 0);
  CHECK(both.out.find("\nper scenario ") != std::string::npos);
  const std::vector<std::string> table = lines(read_file(s / "both.csv"));
  REQUIRE(table.size() == 1 + 2 * 2);
  CHECK(table[0] == std::string(courier::kScenarioBreakdownCsvColumns));
  std::size_t row = 1;
  for (const std::string name : {"open", "dense"}) {
    const Result alone = run_courier(
        with({"compare", s / (name + ".yaml")}, with(base, {"--per-scenario", s / "one.csv"})));
    REQUIRE(alone.status == 0);
    CHECK(alone.out.find("\nper scenario ") == std::string::npos);  // one template: no table
    const std::vector<std::string> one = lines(read_file(s / "one.csv"));
    REQUIRE(one.size() == 3);
    for (std::size_t k = 1; k <= 2; ++k, ++row) {
      CAPTURE(table[row]);
      CHECK(table[row] == one[k]);
      CHECK(fields(table[row])[0] == name);
    }
    // The pooled summary of one template is its row: pr1's simulated mean and bias.
    const std::vector<std::string> pr1 = fields(one[1]);
    CHECK(alone.out.find(fmt::format("\npr1{:>22.1f} +- ", std::stod(pr1[3]))) !=
          std::string::npos);
  }
}

TEST_CASE("compare's page carries every trial's 90% interval as the CSV has it") {
  Scratch s;
  REQUIRE(run_courier({"compare", "--trials", "3", "--schedulers", "pr1", "--csv", s / "t.csv",
                       "--html", s / "p.html", "--threads", "1", "--no-progress"})
              .status == 0);
  const std::string page = read_file(s / "p.html");
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const std::size_t from = page.find(open) + open.size();
  const auto data = nlohmann::json::parse(page.substr(from, page.find("</script>", from) - from));
  const auto rows = rows_by_scheduler(read_file(s / "t.csv"));
  for (std::size_t t = 0; t < 3; ++t) {
    CHECK(data["schedulers"][0]["low"][t].get<double>() ==
          doctest::Approx(std::stod(rows.at("pr1")[t][6])));
    CHECK(data["schedulers"][0]["high"][t].get<double>() ==
          doctest::Approx(std::stod(rows.at("pr1")[t][7])));
  }
  CHECK(page.find("id=\"bars\"") != std::string::npos);
}

TEST_CASE("deliveries from a Moving AI .scen: the start of row K, the goals of rows K..K+N-1") {
  Scratch s;
  const std::string data = std::string(COURIER_DATA_DIR) + "/movingai/dao/";
  courier::testing::write_file(s / "arena.yaml", "world: {map: " + data +
                                                     "arena.map}\n"
                                                     "deliveries: {scen: " +
                                                     data +
                                                     "arena.map.scen, first: 5, count: 8}\n");
  // The .scen read by hand: TAB-separated, start x y at fields 4, 5, goal at 6, 7.
  std::vector<std::vector<int>> rows;
  const std::vector<std::string> text = lines(read_file(data + "arena.map.scen"));
  for (std::size_t i = 1; i < text.size(); ++i) {
    std::istringstream in(text[i]);
    std::vector<std::string> f;
    for (std::string x; std::getline(in, x, '\t');) f.push_back(x);
    rows.push_back({std::stoi(f[4]), std::stoi(f[5]), std::stoi(f[6]), std::stoi(f[7])});
  }
  // The .scen is one of the scenario's inputs, so a batch's fingerprint changes with it.
  std::vector<courier::ScenarioInput> inputs;
  courier::load_scenario(s / "arena.yaml", inputs);
  CHECK(std::count_if(inputs.begin(), inputs.end(), [&](const courier::ScenarioInput& i) {
          return i.role == "scen" && i.path == data + "arena.map.scen";
        }) == 1);
  const courier::World world = courier::build_world(courier::load_scenario(s / "arena.yaml"));
  CHECK(world.start == courier::Cell{rows[5][0], rows[5][1]});
  REQUIRE(world.deliveries.size() == 8);
  for (std::size_t i = 0; i < 8; ++i)
    CHECK(world.deliveries[i] == courier::Cell{rows[5 + i][2], rows[5 + i][3]});
  // It runs, and the tour as given is that of those cells.
  REQUIRE(run_courier({"compare", s / "arena.yaml", "--trials", "2", "--schedulers", "pr1", "--csv",
                       s / "t.csv", "--threads", "1", "--no-progress"})
              .status == 0);
  int given = 0;
  courier::Cell at = world.start;
  for (const courier::Cell& c : world.deliveries) {
    given += std::abs(c.x - at.x) + std::abs(c.y - at.y);
    at = c;
  }
  auto rows_of = rows_by_scheduler(read_file(s / "t.csv"));
  REQUIRE(rows_of["pr1"].size() == 2);
  for (const auto& row : rows_of["pr1"]) CHECK(std::stod(row[11]) == given);
}

TEST_CASE("every series of the scatter has its own colour and marker, thirteen schedulers too") {
  Scratch s;
  REQUIRE(run_courier({"compare", "--trials", "2", "--schedulers",
                       "none,plan-first,greedy,pr1,pr2,pr3,pr1-cl,pr2-cl,pr3-cl,pr1-dp,pr1-voc,"
                       "pr1:paper,pr2:paper",
                       "--plots", s / "plots", "--threads", "1", "--no-progress"})
              .status == 0);
  const std::string scatter = read_file(s / "plots/predicted-vs-simulated.gp");
  std::vector<std::string> styles;
  for (std::size_t at = scatter.find("with points pt "); at != std::string::npos;
       at = scatter.find("with points pt ", at + 1))
    styles.push_back(scatter.substr(at, scatter.find(" title ", at) - at));
  CHECK(styles.size() >= 9);
  std::sort(styles.begin(), styles.end());
  CHECK(std::adjacent_find(styles.begin(), styles.end()) == styles.end());
}
