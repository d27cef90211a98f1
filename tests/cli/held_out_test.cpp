// Predictions on worlds nobody tuned on: `courier compare` on standard
// scenarios seeded from 5001 (docs/results use seeds 1-200, the held-out
// notes 1001 and up), every statistic computed here from the CSV, not read
// from compare's report.
//
// First case (400 trials; skipped under the sanitizers): the 90%
// interval covers 86.5-93.5% of the trials (90% +- 2.3 binomial standard
// errors at n = 400), the bias sum(predicted - simulated) / sum(simulated)
// (compare's "bias %", the estimand docs/results.md reports) lies within
// +-3%, and each paired claim docs/results.md makes holds with its whole 95%
// interval on the claimed side of zero. Second case: exact pins of today's
// figures on 40 of those worlds, change detectors only (any change of
// behaviour moves them; re-pin deliberately, saying why).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli_support.hpp"

namespace {

using courier::testing::read_file;
using courier::testing::run_courier;

// tools/test sets it for the sanitized build, where the 400 trials of the
// statistics take too long: only the pins run there.
bool sanitized() {
  const char* flag = std::getenv("COURIER_SANITIZED");
  return flag != nullptr && std::string(flag) == "1";
}

struct Trial {
  double predicted = 0, simulated = 0, low = 0, high = 0;
};

// Per scheduler label, its trials in trial order: `courier compare` on
// standard worlds from seed 5001, read back from its CSV.
std::map<std::string, std::vector<Trial>> held_out(int trials, const std::string& schedulers) {
  const courier::testing::ScratchDir dir("courier_held_out_test");
  const std::string csv = dir.file("trials.csv").string();
  const auto r = run_courier({"compare", "--trials", std::to_string(trials), "--seed", "5001",
                              "--schedulers", schedulers, "--no-progress", "--csv", csv});
  REQUIRE_MESSAGE(r.status == 0, r.err);
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  // The first eight columns; compare only ever appends more.
  REQUIRE(
      line.rfind("trial,scenario,seed,scheduler,predicted,simulated,predicted_low,predicted_high",
                 0) == 0);
  std::map<std::string, std::vector<Trial>> by;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    REQUIRE(f.size() >= 8);
    by[f[3]].push_back({std::stod(f[4]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7])});
  }
  for (const auto& [name, rows] : by) REQUIRE(rows.size() == static_cast<std::size_t>(trials));
  return by;
}

int covered(const std::vector<Trial>& t) {
  int n = 0;
  for (const Trial& x : t) n += x.low <= x.simulated && x.simulated <= x.high ? 1 : 0;
  return n;
}

// sum(predicted - simulated) / sum(simulated), summed in trial order.
double bias(const std::vector<Trial>& t) {
  double error = 0, simulated = 0;
  for (const Trial& x : t) error += x.predicted - x.simulated, simulated += x.simulated;
  return error / simulated;
}

// mean(simulated a - simulated b) and its 95% half-width (normal, n = 400).
struct Paired {
  double mean = 0, half_width = 0;
};
Paired paired(const std::vector<Trial>& a, const std::vector<Trial>& b) {
  const auto n = static_cast<double>(a.size());
  double sum = 0, squares = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i].simulated - b[i].simulated;
  const double mean = sum / n;
  for (std::size_t i = 0; i < a.size(); ++i)
    squares += std::pow(a[i].simulated - b[i].simulated - mean, 2);
  return {mean, 1.96 * std::sqrt(squares / (n - 1) / n)};
}

}  // namespace

TEST_CASE(
    "held out (seeds 5001-5400): 90% intervals cover 86.5-93.5%, biases are within 3%, and "
    "the documented paired claims hold with their whole 95% intervals" *
    doctest::skip(sanitized())) {
  const auto by = held_out(400,
                           "none,plan-first,greedy,pr1,pr1-cl,pr2,pr2-cl,pr3,pr3-cl,pr1-dp,"
                           "pr1-voc");
  // Measured when this test was written (1f8fcc5): coverage 92.0, 92.0,
  // 89.5, 90.25, 88.0, 88.0%; bias -0.65, -0.65, -1.42, -2.76, +0.59,
  // +0.59%. pr1-cl's -2.76% (+-1.5% at 95%) is a real bias, not noise;
  // docs/results.md reports -1.7% on seeds 1-200. (The mean of the per-trial
  // errors (predicted - simulated) / simulated is another estimand: pr2's is
  // +5.6%, since pr2's completions spread widely and the ratio is convex.)
  for (const char* s : {"plan-first", "greedy", "pr1", "pr1-cl", "pr2", "pr3"}) {
    CAPTURE(s);
    const std::vector<Trial>& t = by.at(s);
    const double coverage = covered(t) / 400.0;
    CHECK(coverage >= 0.865);
    CHECK(coverage <= 0.935);
    CHECK(std::abs(bias(t)) <= 0.03);
  }
  // docs/results.md: pr1 beats none and plan-first, pr2 beats pr1, every
  // closed loop beats its open loop, the DP monitor beats the myopic rule
  // (all "better": the whole interval below zero) ...
  const std::vector<std::pair<std::string, std::string>> better{
      {"pr1", "none"},   {"pr1", "plan-first"}, {"pr2", "pr1"},       {"pr1-cl", "pr1"},
      {"pr2-cl", "pr2"}, {"pr3-cl", "pr3"},     {"pr1-dp", "pr1-voc"}};
  for (const auto& [a, b] : better) {
    const Paired d = paired(by.at(a), by.at(b));
    CAPTURE(a + " - " + b);
    CAPTURE(d.mean);
    CAPTURE(d.half_width);
    CHECK(d.mean + d.half_width < 0);
  }
  // ... and is no worse than the closed loop it monitors (its interval not
  // wholly above zero; measured -10.1 +- 5.8 s: better here).
  const Paired dp = paired(by.at("pr1-dp"), by.at("pr1-cl"));
  CHECK(dp.mean - dp.half_width <= 0);
  // pr3 simulates as pr2 (the prefix does not pay on standard worlds), and
  // greedy as plan-first (both plan every path whole while the robot waits;
  // to the last bits of the sums). Closed loop, priced by expected use per
  // class of leg length, Pr-III sometimes keeps a short prefix (its
  // planning is cheaper so priced): pr3-cl is then no worse than pr2-cl.
  const Paired closed = paired(by.at("pr3-cl"), by.at("pr2-cl"));
  CHECK(closed.mean - closed.half_width <= 0);
  for (const auto& [a, b] :
       std::vector<std::pair<std::string, std::string>>{{"pr3", "pr2"}, {"greedy", "plan-first"}}) {
    CAPTURE(a + " = " + b);
    const double tolerance = a == "greedy" ? 1e-12 : 0.0;
    int differ = 0;
    for (std::size_t i = 0; i < 400; ++i) {
      const double x = by.at(a)[i].simulated, y = by.at(b)[i].simulated;
      differ += std::abs(x - y) > tolerance * y ? 1 : 0;
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("change detectors: today's coverage counts and biases on seeds 5001-5040, exactly") {
  // Not statistics: pins of the deterministic figures (1f8fcc5; pr1-cl's
  // bias re-pinned when its up-front prediction became its own policy's
  // forecast, tools/runs/closed_loop_forecast.hpp) so that any change of
  // predictions or simulations on held-out worlds shows here.
  const auto by = held_out(40, "plan-first,greedy,pr1,pr1-cl,pr2,pr3");
  const std::map<std::string, std::pair<int, double>> pinned{
      {"plan-first", {34, -0.041448368631017876}}, {"greedy", {34, -0.041448368631017876}},
      {"pr1", {37, -0.01448932788510179}},         {"pr1-cl", {32, -0.074147067860399818}},
      {"pr2", {35, -0.01674108731599109}},         {"pr3", {35, -0.01673880026583822}}};
  for (const auto& [s, pin] : pinned) {
    CAPTURE(s);
    CHECK(covered(by.at(s)) == pin.first);
    CHECK(std::abs(bias(by.at(s)) - pin.second) <= 1e-9);
  }
}
