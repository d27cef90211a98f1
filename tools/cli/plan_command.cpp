// courier plan SCENARIO.yaml [--json]: the deliberation schedule alone, from
// the profiles, with no simulation (abstract scenarios: legs, no grid; grid
// scenarios: the legs of their world's initial tour).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>

#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/profile_used.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {
namespace {

struct PlanOptions {
  std::string scenario;
  bool json = false;
  int width = 64;
  std::optional<std::uint64_t> seed;
  std::string scheduler;
  std::vector<std::string> set;  // --set KEY=VALUE
  bool resolved = false;         // --resolved
};

// A text Gantt chart like the paper's Figure 4: per leg, its deliberation
// slices ('#') and its travel ('-') on one time axis.
std::string gantt(const scheduling::Schedule& s, int width) {
  const double horizon = std::max(s.predicted_completion, 1e-12);
  auto column = [&](double t) {
    return std::clamp(static_cast<int>(std::lround(t / horizon * width)), 0, width);
  };
  std::string out =
      fmt::format("{:>8} |{}| t = 0 .. {:.2f}\n", "", std::string(width, ' '), horizon);
  if (s.tour_improvement > 0) {
    std::string row(width, ' ');
    for (const auto& slice : s.processor)
      if (slice.kind == scheduling::SliceKind::tour)
        for (int c = column(slice.start);
             c < std::max(column(slice.end), column(slice.start) + 1) && c < width; ++c)
          row[c] = '~';
    out += fmt::format("{:>8} |{}|\n", "tour", row);
  }
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    std::string row(width, ' ');
    const auto& leg = s.legs[i];
    for (int c = column(leg.begin); c < column(leg.end) && c < width; ++c) row[c] = '-';
    for (const auto& slice : s.processor)
      if (slice.kind == scheduling::SliceKind::path && slice.leg == i && slice.end > slice.start)
        for (int c = column(slice.start);
             c < std::max(column(slice.end), column(slice.start) + 1) && c < width; ++c)
          row[c] = '#';
    out += fmt::format("{:>8} |{}|\n", fmt::format("leg {}", i + 1), row);
  }
  out += fmt::format("{:>8}  '#' deliberation, '-' travel{}\n", "",
                     s.tour_improvement > 0 ? ", '~' tour improvement" : "");
  return out;
}

// Times and deliberation in fixed decimals as `run` prints them; distances
// too, or as integers when every leg's is one (grid legs).
void print_plan(std::ostream& out, const Prediction& p, const std::string& profile, int width) {
  const scheduling::Schedule& s = p.schedule;
  out << fmt::format("scheduler {}: predicted completion {:.1f} s {}, profile {}\n",
                     scheduling::traits(s.scheduler).name, s.predicted_completion,
                     p.interval
                         ? fmt::format("(90%: {:.1f}-{:.1f})", (*p.interval)[0], (*p.interval)[1])
                         : std::string("(no interval: the profile measured no spread of legs)"),
                     profile);
  // The legs of an expected improved tour are Sched-2's (Pr-III's after its
  // prefix): what `run` re-plans with Sched-1 once the tour is improved.
  if (std::any_of(s.legs.begin(), s.legs.end(), [](const auto& leg) { return leg.expected; }))
    out << "up front: '(expected)' legs are the expected improved tour's, equal in length; once "
           "the tour is improved, run re-plans them with Sched-1 on the improved tour's legs\n";
  if (s.tour_improvement > 0)
    out << fmt::format("tour improvement {:.2f} s before path planning\n", s.tour_improvement);
  if (s.prefix > 0)
    out << fmt::format("prefix of {} legs planned before tour improvement\n", s.prefix);
  const bool whole = std::all_of(s.legs.begin(), s.legs.end(), [](const auto& leg) {
    return leg.distance == std::floor(leg.distance) && std::abs(leg.distance) < 1e15;
  });
  out << fmt::format("{:>5} {:>10} {:>12} {:>10} {:>10}\n", "leg", "distance", "deliberation",
                     "begin", "end");
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    const auto& leg = s.legs[i];
    out << fmt::format(
        "{:>5} {:>10} {:>12.2f} {:>10.2f} {:>10.2f}{}\n", i + 1,
        whole ? fmt::format("{:.0f}", leg.distance) : fmt::format("{:.2f}", leg.distance),
        leg.deliberation, leg.begin, leg.end, leg.expected ? "  (expected)" : "");
  }
  out << "(deliberation, begin and end in seconds)\n";
  out << '\n' << gantt(s, width);
}

}  // namespace

void add_plan_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Compute a deliberation schedule from the profiles, without simulating it");
  cmd->add_option("scenario", o->scenario, "Scenario YAML (abstract: legs; or a grid scenario)")
      ->required()
      ->type_name("FILE");
  cmd->add_flag(
      "--json", o->json,
      "Print {scheduler, predicted_completion, tour_improvement, legs, processor} as JSON");
  cmd->add_option("--width", o->width, "Columns of the text Gantt chart, 10 to 1000")
      ->check(range_check(10, 1000))
      ->type_name("N");
  cmd->add_option("--seed", o->seed,
                  "Override the scenario's seed (grid scenarios: the world and its deliveries)")
      ->type_name("N");
  cmd->add_option("--scheduler", o->scheduler, "Override the scenario's scheduler")
      ->type_name("NAME")
      ->check(scheduler_name());
  add_set_option(*cmd, o->set);
  add_resolved_flag(*cmd, o->resolved);
  cmd->callback([o, io] {
    const ResolvedScenario opened =
        open_scenario(o->scenario, command_overrides(o->seed, o->scheduler, o->set));
    if (o->resolved) {
      io.out << describe(opened);
      return;
    }
    const Scenario& s = opened.scenario();
    const Prediction predicted = scenario_prediction(opened, plan_scenario(opened));
    if (o->json)
      io.out << dump_checked(plan_json(s, predicted), o->scenario) << '\n';
    else
      print_plan(io.out, predicted, to_string(profile_used(s)), o->width);
  });
}

}  // namespace courier
