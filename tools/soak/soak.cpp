// courier_soak: many random grid scenarios through every scheduler, with the
// invariants checked (issue 7; not in CI: tools/soak builds and runs it).
//
// Each scenario is drawn from its own seed (splitmix of --seed and its
// index), written as scenario YAML and read back with parse_scenario, then
// run as `courier run --scheduler S` does (open_scenario, prepare_run,
// Execution::run) under every scheduler of scheduling/scheduler.hpp's table
// (none, plan-first, greedy, pr1, pr2, pr3 and the closed loops and
// monitors). Checked per run, one function each:
//   execution   the execution's own checks (sim/execution.hpp) found nothing
//   feasible    scheduling::check_feasible accepts the schedule
//   tour        the final tour is a permutation of the deliveries, the legs
//               run through it in order, every leg finished, the robot ends
//               on the last delivery
//   moves       every move enters a 4-adjacent free cell, starting at the
//               start; per leg the moves match planned + fallback cells
//   time        event times never decrease; legs never overlap
//   processor   slices never overlap, none exceeds its allotment, and all
//               deliberation (tour improvement included) fits the
//               processor's elapsed time
//   bound       the completion is finite and >= sum of BFS distances of the
//               final tour / v; a complete path is a shortest one
//   model       the baselines, where the model is exact (by their traits):
//               one that never plans (`none`) drives every leg with the
//               navigator from time 0 (the time of navigate()'s path); one
//               that plans everything first (`plan-first`) departs once all
//               planning is done and then drives shortest paths back to
//               back; their predictions equal their closed forms; one that
//               plans on arrival (`greedy`) plans each path fully once at
//               its start
//   determinism a sample re-run gives byte-identical run_json and trace
//   exception   no exception other than an expected InputError
//   profile     the soak's shortcut to the default profile (see Case)
//               gives what scenario_profile() gives
// Expected InputErrors (counted, not violations), told apart by kind(): a
// world too small for its deliveries (Kind::world); a scheduler that needs a
// tour profile, without one, outside the calibrated range (Kind::uncalibrated).
// Violating scenarios are written to --out as <index>-<scheduler>.yaml for
// `courier run --scheduler S FILE`. Results do not depend on --threads.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "scheduling/feasibility.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/bfs.hpp"
#include "sim/input_error.hpp"
#include "sim/navigator.hpp"
#include "sim/rng.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier::soak {
namespace {

constexpr std::array<const char*, 11> kInvariants = {"execution",   "feasible",  "tour",   "moves",
                                                     "time",        "processor", "bound",  "model",
                                                     "determinism", "exception", "profile"};

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double log_uniform(Rng& rng, double lo, double hi) {
  return lo * std::exp(rng.uniform() * std::log(hi / lo));
}

// Doubles in the shortest form that reads back exactly.
std::string num(double x) { return fmt::format("{}", x); }

// One random grid scenario as YAML (without `scheduler`: each run sets it).
std::string random_scenario(std::uint64_t index, std::uint64_t seed) {
  Rng rng(splitmix(seed ^ splitmix(index)));
  const int width = rng.between(8, 64);
  const int height = rng.between(8, 64);
  const double density = 0.35 * rng.uniform();
  const int deliveries = rng.between(1, 15);
  const double speed = log_uniform(rng, 0.5, 2.0);
  // The default profile's first slope c is about 3.5 at 0.3 s per expansion
  // and scales with 1 / cost: this spans c from ~100 down to ~0.2.
  const double expansion_cost = log_uniform(rng, 0.01, 5.0);
  const double exchange_cost = log_uniform(rng, 0.002, 0.5);
  const bool carry_over = rng.below(2) == 1;
  // One t0: with a tour_profile its exchange_time is the exchange cost.
  const bool tour_profile = rng.below(2) == 0;
  std::string y = fmt::format("name: soak-{}\nseed: {}\n", index, rng.next());
  y += fmt::format("world: {{width: {}, height: {}, obstacle_density: {}}}\n", width, height,
                   num(density));
  y += fmt::format("robot: {{speed: {}}}\ndeliveries: {}\n", num(speed), deliveries);
  y += fmt::format("planning: {{expansion_cost: {}, carry_over: {}{}}}\n", num(expansion_cost),
                   carry_over ? "true" : "false",
                   tour_profile ? "" : ", exchange_cost: " + num(exchange_cost));
  if (rng.below(4) == 0)
    y += fmt::format("motion: {{unplanned_speed_factor: {}, wall_following_speed_factor: {}}}\n",
                     num(0.2 + 0.8 * rng.uniform()), num(0.5 + 0.5 * rng.uniform()));
  switch (rng.below(6)) {
    case 0: {  // the paper's one-slope form
      const double a = 1 + 0.2 * rng.uniform();
      y += fmt::format("profile: {{speed: {}, a: {}, b: {}, tau_pt: {}}}\n", num(speed), num(a),
                       num(a + 3 * rng.uniform()), num(log_uniform(rng, 0.01, 5.0)));
      break;
    }
    case 1: {  // a random convex piecewise profile
      const int points = rng.between(1, 4);
      double x = 0, yv = (1 + 3 * rng.uniform()) / speed, slope = log_uniform(rng, 0.1, 20.0);
      y += fmt::format("profile: {{breakpoints: [[0, {}]", num(yv));
      for (int i = 1; i < points; ++i) {
        const double dx = log_uniform(rng, 0.01, 2.0);
        const double dy = std::min(slope * dx, 0.6 * yv);
        x += dx;
        yv -= dy;
        slope = dy / dx * (0.2 + 0.8 * rng.uniform());
        y += fmt::format(", [{}, {}]", num(x), num(yv));
      }
      y += "]}\n";
      break;
    }
    default:  // the calibrated default
      break;
  }
  if (tour_profile) {
    // D* near 0.7 sqrt(n A), sometimes above the initial tour.
    const double n = deliveries + 1;
    const double optimal = 0.7 * std::sqrt(n * width * height) * (0.5 + rng.uniform());
    y += fmt::format("tour_profile: {{optimal_length: {}, lambda: {}, exchange_time: {}}}\n",
                     num(optimal), num(log_uniform(rng, 0.02, 1.0)), num(exchange_cost));
  }
  return y;
}

struct Violation {
  std::string invariant;
  std::string what;
};

struct RunResult {
  std::string json;   // run_json, dumped
  std::string trace;  // every trace entry, for determinism
  std::vector<Violation> violations;
  bool rejected = false;  // an expected InputError
  std::string rejection;
};

// Where the checks report: fail("invariant", "what went wrong").
class Findings {
 public:
  explicit Findings(std::vector<Violation>& out) : out_(&out) {}
  void operator()(const char* invariant, std::string what) const {
    out_->push_back({invariant, std::move(what)});
  }

 private:
  std::vector<Violation>* out_;
};

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

// The default profile a scheduler plans with (tools/runs/planning.cpp's
// scenario_profile): the improved tour's legs for those that improve it.
bool improved_tour(const scheduling::SchedulerTraits& scheduler) {
  return scheduler.profile == scheduling::ProfileVariant::improved_order;
}

// What runs of one scenario share: the scenario as parsed (each run sets
// its scheduler, as `courier run --scheduler` does), the default profiles
// and BFS distances between its locations.
// Speed: the calibrated default profile is re-read from its YAML text on
// every call (tools/scenario/default_profile.cpp), most of a small run's time; with
// `prefill` each run gets the very profile scenario_profile() would return
// as its own. Unprefilled (sampled) runs take the default path itself and
// check that the two agree (invariant `profile`).
struct Case {
  std::string yaml;
  std::optional<Scenario> scenario;
  std::string parse_error;
  bool prefill = false;
  std::array<std::optional<scheduling::PathProfile>, 2> defaults;  // standard, improved tour
  std::map<std::pair<std::size_t, std::size_t>, int> shortest;     // by Grid::index

  const scheduling::PathProfile& default_profile(const scheduling::SchedulerTraits& scheduler) {
    const bool improved = improved_tour(scheduler);
    auto& p = defaults[improved ? 1 : 0];
    if (!p) p = default_path_profile(scenario->expansion_cost, scenario->speed, improved);
    return *p;
  }

  int bfs(const Grid& grid, Cell from, Cell to) {
    const auto key = std::make_pair(grid.index(from), grid.index(to));
    const auto it = shortest.find(key);
    if (it != shortest.end()) return it->second;
    return shortest[key] = bfs_distance(grid, from, to);
  }
};

// ---- Before the run ----

// The reason an InputError is expected (counted, not a violation), or none.
std::optional<std::string> expected_rejection(const InputError& e,
                                              const scheduling::SchedulerTraits& scheduler) {
  if (e.kind() == InputError::Kind::uncalibrated && scheduler.needs_tour_profile)
    return "no tour model";
  if (e.kind() == InputError::Kind::world) return "world too small";
  return std::nullopt;
}

// The run `courier run --scheduler S` would make, or null (an expected
// rejection, or an exception: both recorded in `r`).
std::unique_ptr<PreparedRun> prepare(Case& c, const scheduling::SchedulerTraits& scheduler,
                                     RunResult& r) {
  const Findings fail(r.violations);
  try {
    Scenario s = *c.scenario;
    if (c.prefill && !s.profile) s.profile = c.default_profile(scheduler);
    // Opened as `courier run --scheduler S` opens a scenario, but its random
    // worlds are not calibrated: they plan with the built-in profile,
    // rescaled (and none asks for `profile: auto`).
    ScenarioOverrides overrides;
    overrides.scheduler = std::string(scheduler.name);
    overrides.calibrate_by_default = false;
    return prepare_run(open_scenario(std::move(s), overrides, "use 'courier plan'"));
  } catch (const InputError& e) {
    if (const auto reason = expected_rejection(e, scheduler)) {
      r.rejected = true;
      r.rejection = *reason;
    } else {
      fail("exception", std::string("InputError: ") + e.what());
    }
  } catch (const std::exception& e) {
    fail("exception", std::string("preparing: ") + e.what());
  }
  return nullptr;
}

// ---- During the run: every trace entry ----

// Invariants `time` (event times never decrease) and `moves` (each move
// enters a 4-adjacent free cell; nothing else moves the robot), checked as
// the events happen; counts the moves of each leg and, with `record`, keeps
// the trace as text for the determinism check.
class EventChecks {
 public:
  EventChecks(const World& world, bool record, Findings fail)
      : grid_(&world.grid),
        record_(record),
        fail_(fail),
        at_(world.start),
        moves_(world.deliveries.size() + 1, 0) {}

  void operator()(const TraceEvent& t) {
    if (record_)
      trace_ += fmt::format("{} {} {} {} {},{} {}\n", t.number, num(t.time), to_string(t.kind()),
                            t.leg, t.cell.x, t.cell.y, t.detail);
    check_time(t);
    check_move(t);
    at_ = t.cell;
  }

  // Moves made on each leg, by 1-based leg index.
  const std::vector<int>& moves() const { return moves_; }
  std::string take_trace() { return std::move(trace_); }

 private:
  void check_time(const TraceEvent& t) {
    if (t.time < last_time_)
      fail_("time", fmt::format("event {} at {} < {}", t.number, t.time, last_time_));
    last_time_ = t.time;
  }

  void check_move(const TraceEvent& t) {
    if (t.kind() == EventKind::move) {
      if (manhattan(at_, t.cell) != 1 || !grid_->free(t.cell))
        fail_("moves",
              fmt::format("move from ({},{}) to ({},{})", at_.x, at_.y, t.cell.x, t.cell.y));
      if (t.leg >= 1 && static_cast<std::size_t>(t.leg) < moves_.size()) ++moves_[t.leg];
    } else if (t.cell != at_) {
      fail_("moves", fmt::format("a {} event moved the robot", to_string(t.kind())));
    }
  }

  const Grid* grid_;
  bool record_;
  Findings fail_;
  Cell at_;
  double last_time_ = 0;
  std::vector<int> moves_;
  std::string trace_;
};

// Runs the execution to its end; false (after a violation) if it threw.
bool execute(Execution& e, const Findings& fail) {
  try {
    e.run();
    return true;
  } catch (const std::exception& ex) {
    fail("exception", std::string("running: ") + ex.what());
    return false;
  }
}

// ---- After the run: one check per invariant ----

// The legs that have a tour position (all of them unless `tour` fails).
std::size_t tour_legs(const Execution& e) { return std::min(e.legs().size(), e.tour().size()); }

// BFS length of each leg with a tour position (0 for the others).
std::vector<int> shortest_legs(Case& c, const Grid& grid, const Execution& e) {
  std::vector<int> shortest(e.legs().size(), 0);
  for (std::size_t i = 0; i < tour_legs(e); ++i)
    shortest[i] = c.bfs(grid, e.legs()[i].from, e.legs()[i].to);
  return shortest;
}

// When the last deliberation slice ended.
double processor_end(const Execution& e) {
  double end = 0;
  for (const LegRecord& leg : e.legs()) end = std::max(end, leg.deliberation_end);
  return end;
}

// `execution`: the execution's own checks (sim/execution.hpp) found nothing.
void check_execution(const Execution& e, const Findings& fail) {
  for (const std::string& text : e.violations()) fail("execution", text);
}

// `profile`: a run that took the default profile itself got what the soak's
// shortcut (Case::default_profile) gives prefilled runs.
void check_default_profile(Case& c, const scheduling::SchedulerTraits& scheduler,
                           const PreparedRun& run, const scheduling::PathProfile& profile,
                           const Findings& fail) {
  if (c.prefill || run.scenario.profile) return;
  const scheduling::PathProfile& mine = c.default_profile(scheduler);
  bool same = mine.breakpoints().size() == profile.breakpoints().size() &&
              mine.complete_at() == profile.complete_at();
  for (std::size_t i = 0; same && i < mine.breakpoints().size(); ++i)
    same = mine.breakpoints()[i].x == profile.breakpoints()[i].x &&
           mine.breakpoints()[i].y == profile.breakpoints()[i].y;
  if (!same) fail("profile", "the soak's default profile differs from scenario_profile's");
}

// `feasible`: scheduling::check_feasible accepts the schedule (Pr-III's
// prefix keeps the given order and its profile; pr1 plans each leg with its
// class's profile where the profile has classes).
void check_feasibility(const PreparedRun& run, const scheduling::PathProfile& profile,
                       const Findings& fail) {
  const std::vector<scheduling::PathProfile> per_leg =
      scenario_leg_profiles(run.resolved, schedule_distances(run.scheduled));
  const scheduling::PathProfile& given =
      run.resolved.model(scheduling::ProfileVariant::given_order).profile;
  const auto bad = per_leg.empty() ? scheduling::check_feasible(run.scheduled, profile, given)
                                   : scheduling::check_feasible(run.scheduled, per_leg);
  if (bad) fail("feasible", *bad);
  // An open loop's prediction re-times the legs by expected waits and
  // nothing else; a closed loop's is its policy's forecast (each leg's mean
  // begin and end over its replays, tools/runs/closed_loop_forecast.hpp),
  // whose legs still follow one another, one per scheduled leg.
  const scheduling::Schedule& predicted = run.schedule;
  const bool forecast = run.resolved.traits().closed_loop();
  if (predicted.legs.size() != run.scheduled.legs.size())
    fail("feasible", fmt::format("{} predicted legs against {} scheduled", predicted.legs.size(),
                                 run.scheduled.legs.size()));
  double arrival = 0;
  for (std::size_t i = 0; i < std::min(predicted.legs.size(), run.scheduled.legs.size()); ++i) {
    const scheduling::LegPlan& a = predicted.legs[i];
    const scheduling::LegPlan& b = run.scheduled.legs[i];
    const bool retimed =
        forecast ? a.end >= a.begin
                 : close(a.end - a.begin, b.end - b.begin) && a.deliberation == b.deliberation;
    if (a.begin < arrival - 1e-9 * std::max(1.0, arrival) || !retimed)
      fail("feasible", fmt::format("predicted leg {} [{}, {}] against scheduled [{}, {}]", i + 1,
                                   a.begin, a.end, b.begin, b.end));
    arrival = a.end;
  }
  if (!predicted.legs.empty() && !close(predicted.predicted_completion, arrival))
    fail("feasible", fmt::format("predicted completion {} is not the last leg's end {}",
                                 predicted.predicted_completion, arrival));
}

// `tour`: the final tour is a permutation of the deliveries, the legs run
// through it in order, every leg finished, the robot ends on the last delivery.
void check_tour_order(const World& w, const Execution& e, const Findings& fail) {
  const std::vector<Cell>& tour = e.tour();
  const std::vector<LegRecord>& legs = e.legs();
  std::vector<Cell> a = tour, b = w.deliveries;
  auto less = [](Cell p, Cell q) { return p.y != q.y ? p.y < q.y : p.x < q.x; };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  if (a != b) fail("tour", "the final tour is not a permutation of the deliveries");
  if (legs.size() != tour.size()) fail("tour", "leg count differs from tour length");
  if (!e.done()) fail("tour", "not every delivery was made");
  if (!tour.empty() && e.robot() != tour.back())
    fail("tour", "the robot is not on the last delivery");
  for (std::size_t i = 0; i < tour_legs(e); ++i) {
    const LegRecord& leg = legs[i];
    const Cell from = i == 0 ? w.start : tour[i - 1];
    if (leg.from != from || leg.to != tour[i])
      fail("tour", fmt::format("leg {} is not tour leg {}", i + 1, i + 1));
    if (!leg.started || !leg.finished) fail("tour", fmt::format("leg {} never finished", i + 1));
  }
}

// `moves`: per leg, the moves made match its planned + fallback cells.
void check_leg_moves(const Execution& e, const std::vector<int>& moves, const Findings& fail) {
  for (std::size_t i = 0; i < tour_legs(e); ++i) {
    const LegRecord& leg = e.legs()[i];
    if (moves[i + 1] != leg.planned_cells + leg.fallback_cells)
      fail("moves", fmt::format("leg {}: {} moves but {} planned + {} fallback cells", i + 1,
                                moves[i + 1], leg.planned_cells, leg.fallback_cells));
  }
}

// `bound`: every leg is reachable, a complete path is a shortest one, and
// the completion is finite and >= the sum of the legs' BFS lengths / v.
void check_lower_bound(const Execution& e, const std::vector<int>& shortest, double v,
                       const Findings& fail) {
  double bound = 0;
  for (std::size_t i = 0; i < tour_legs(e); ++i) {
    const LegRecord& leg = e.legs()[i];
    if (shortest[i] < 0) fail("bound", fmt::format("leg {} unreachable", i + 1));
    bound += shortest[i] / v;
    if (leg.path_complete && (leg.planned_cells != shortest[i] || leg.fallback_cells != 0))
      fail("bound", fmt::format("leg {}: complete path of {} + {} cells, shortest {}", i + 1,
                                leg.planned_cells, leg.fallback_cells, shortest[i]));
  }
  const double completion = e.simulated_completion();
  if (!std::isfinite(completion) || completion < bound * (1 - 1e-12))
    fail("bound", fmt::format("completion {} below the lower bound {}", completion, bound));
}

// `time`: each leg ends after it begins, and begins after the last one ended.
void check_leg_times(const Execution& e, const Findings& fail) {
  const std::vector<LegRecord>& legs = e.legs();
  for (std::size_t i = 0; i < tour_legs(e); ++i) {
    const LegRecord& leg = legs[i];
    if (leg.end < leg.begin || (i > 0 && leg.begin < legs[i - 1].end))
      fail("time", fmt::format("leg {} runs [{}, {}]", i + 1, leg.begin, leg.end));
  }
}

// `processor`: slices never overlap, none exceeds its allotment or takes
// other than its expansions' cost, each ends before its leg begins, and all
// deliberation (tour improvement included) fits the processor's elapsed time.
void check_processor(const PreparedRun& run, const Findings& fail) {
  const Execution& e = *run.execution;
  const std::vector<LegRecord>& legs = e.legs();
  const double improving = static_cast<double>(e.tour_exchanges()) * run.scenario.exchange_cost;
  double busy = improving, previous_end = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegRecord& leg = legs[i];
    const double used = leg.realised_deliberation();
    if (leg.deliberation_start < previous_end * (1 - 1e-12) - 1e-12 || used < 0)
      fail("processor", fmt::format("leg {} slice [{}, {}] overlaps", i + 1, leg.deliberation_start,
                                    leg.deliberation_end));
    if (used > leg.allotted * (1 + 1e-9) + 1e-12 ||
        leg.allotted <
            std::min(leg.scheduled_allotment, std::numeric_limits<double>::max()) * (1 - 1e-12) -
                1e-12)
      fail("processor", fmt::format("leg {}: used {} of realised {} (scheduled {})", i + 1, used,
                                    leg.allotted, leg.scheduled_allotment));
    if (!close(used, static_cast<double>(leg.expansions) * run.scenario.expansion_cost))
      fail("processor", fmt::format("leg {}: {} s for {} expansions", i + 1, used, leg.expansions));
    if (leg.deliberation_end > leg.begin)
      fail("processor", fmt::format("leg {} left before its plan", i + 1));
    busy += used;
    previous_end = leg.deliberation_end;
  }
  const double end = processor_end(e);
  if (busy > end * (1 + 1e-9) + 1e-9)
    fail("processor", fmt::format("{} s of deliberation in {} s", busy, end));
  if (run.schedule.tour_improvement <= 0 && e.tour_exchanges() != 0)
    fail("processor", "exchanges without tour improvement");
}

// `model` for a baseline that never plans (`none`): the navigator drives
// every leg from time 0, each in the time of navigate()'s path, and the
// prediction is the closed form sum of travel_time(d, 0).
void check_never_plans(const scheduling::SchedulerTraits& scheduler, const PreparedRun& run,
                       const scheduling::PathProfile& profile, const Findings& fail) {
  const std::vector<LegRecord>& legs = run.execution->legs();
  const double v = run.scenario.speed;
  double predicted = 0, t = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegRecord& leg = legs[i];
    predicted += profile.travel_time(leg.distance, 0);
    const NavigatorRun nav = navigate(run.world.grid, leg.from, leg.to, {}, 1 << 24);
    const double expected = run.scenario.motion.unplanned_time(nav.steps, nav.wall_steps, v);
    if (leg.expansions != 0 || leg.planned_cells != 0 ||
        leg.fallback_cells != static_cast<int>(nav.steps) || !close(leg.begin, t) ||
        !close(leg.end - leg.begin, expected))
      fail("model",
           fmt::format("{} leg {}: [{}, {}] with {} fallback cells, navigate(): {} cells in {} s",
                       scheduler.name, i + 1, leg.begin, leg.end, leg.fallback_cells, nav.steps,
                       expected));
    t = leg.end;
  }
  if (!close(predicted, run.schedule.predicted_completion))
    fail("model", fmt::format("{} predicted {}, closed form {}", scheduler.name,
                              run.schedule.predicted_completion, predicted));
}

// `model` for a baseline that plans everything first (`plan-first`): the
// robot departs once all planning is done and drives shortest paths back to
// back; the prediction is the closed form sum of full deliberation + travel.
void check_plans_everything_first(const scheduling::SchedulerTraits& scheduler,
                                  const PreparedRun& run, const scheduling::PathProfile& profile,
                                  const std::vector<int>& shortest, const Findings& fail) {
  const std::vector<LegRecord>& legs = run.execution->legs();
  const double v = run.scenario.speed;
  const double planned = processor_end(*run.execution);
  double predicted = 0, t = planned;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegRecord& leg = legs[i];
    predicted += profile.complete_deliberation(leg.distance) + profile.planned_travel(leg.distance);
    if (!leg.path_complete || !close(leg.begin, t) || !close(leg.end - leg.begin, shortest[i] / v))
      fail("model", fmt::format("{} leg {}: [{}, {}] complete={}, planning done at {}, shortest {}",
                                scheduler.name, i + 1, leg.begin, leg.end, leg.path_complete,
                                planned, shortest[i]));
    t = leg.end;
  }
  if (!close(predicted, run.schedule.predicted_completion))
    fail("model", fmt::format("{} predicted {}, closed form {}", scheduler.name,
                              run.schedule.predicted_completion, predicted));
}

// `model` for a baseline that plans each leg on arrival (`greedy`): every
// leg's path is planned fully, not before the robot reaches its start, and
// driven in shortest-path time.
void check_plans_on_arrival(const scheduling::SchedulerTraits& scheduler, const PreparedRun& run,
                            const std::vector<int>& shortest, const Findings& fail) {
  const std::vector<LegRecord>& legs = run.execution->legs();
  const double v = run.scenario.speed;
  for (std::size_t i = 0; i < legs.size(); ++i)
    if (!legs[i].path_complete || !close(legs[i].end - legs[i].begin, shortest[i] / v) ||
        legs[i].deliberation_start < (i == 0 ? 0.0 : legs[i - 1].end))
      fail("model",
           fmt::format("{} leg {} not planned at its start, fully", scheduler.name, i + 1));
}

// `model`: the baselines' closed forms, where the model is exact.
void check_closed_forms(const scheduling::SchedulerTraits& scheduler, const PreparedRun& run,
                        const scheduling::PathProfile& profile, const std::vector<int>& shortest,
                        const Findings& fail) {
  if (!scheduler.baseline) return;
  if (!scheduler.plans_until_complete)
    check_never_plans(scheduler, run, profile, fail);
  else if (scheduler.plans_everything_first)
    check_plans_everything_first(scheduler, run, profile, shortest, fail);
  else if (scheduler.departs_after_arrival)
    check_plans_on_arrival(scheduler, run, shortest, fail);
}

// Runs one scenario under one scheduler and checks everything above;
// `record` keeps the trace and run_json for the determinism check.
RunResult run_one(Case& c, const scheduling::SchedulerTraits& scheduler, bool record) {
  RunResult r;
  const Findings fail(r.violations);
  if (!c.scenario) {
    fail("exception", "parsing: " + c.parse_error);
    return r;
  }
  const std::unique_ptr<PreparedRun> run = prepare(c, scheduler, r);
  if (!run) return r;
  Execution& e = *run->execution;
  EventChecks events(run->world, record, fail);
  e.set_trace([&events](const TraceEvent& t) { events(t); });
  if (!execute(e, fail)) return r;
  r.trace = events.take_trace();
  if (record) r.json = run_json(*run).dump();

  const scheduling::PathProfile& profile = run->resolved.model().profile;
  const std::vector<int> shortest = shortest_legs(c, run->world.grid, e);
  check_execution(e, fail);
  check_default_profile(c, scheduler, *run, profile, fail);
  check_feasibility(*run, profile, fail);
  check_tour_order(run->world, e, fail);
  check_leg_moves(e, events.moves(), fail);
  check_lower_bound(e, shortest, run->scenario.speed, fail);
  check_leg_times(e, fail);
  check_processor(*run, fail);
  check_closed_forms(scheduler, *run, profile, shortest, fail);
  return r;
}

struct Totals {
  std::uint64_t scenarios = 0, runs = 0, rejected = 0, redone = 0;
  std::map<std::string, std::uint64_t> violations;  // per invariant
  std::map<std::string, std::uint64_t> rejections;  // per reason
  std::map<std::string, std::uint64_t> by_scheduler;
  std::vector<std::string> examples;

  void add(const Totals& o) {
    scenarios += o.scenarios;
    runs += o.runs;
    rejected += o.rejected;
    redone += o.redone;
    for (const auto& [k, n] : o.violations) violations[k] += n;
    for (const auto& [k, n] : o.rejections) rejections[k] += n;
    for (const auto& [k, n] : o.by_scheduler) by_scheduler[k] += n;
    examples.insert(examples.end(), o.examples.begin(), o.examples.end());
  }
};

struct Options {
  std::uint64_t scenarios = 100000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::uint64_t determinism_every = 20;
  std::string out = "soak-violations";
};

void soak_one(std::uint64_t index, const Options& o, Totals& t, std::mutex& io) {
  Case c;
  c.yaml = random_scenario(index, o.seed);
  const bool sampled = o.determinism_every != 0 && index % o.determinism_every == 0;
  try {
    c.scenario = parse_scenario(c.yaml, "soak.yaml");
    c.prefill = !sampled;
  } catch (const std::exception& e) {
    c.parse_error = e.what();
  }
  const std::string& yaml = c.yaml;
  ++t.scenarios;
  for (const scheduling::SchedulerTraits& scheduler : scheduling::schedulers()) {
    const std::string name(scheduler.name);
    RunResult r = run_one(c, scheduler, sampled);
    ++t.runs;
    if (r.rejected) {
      ++t.rejected;
      ++t.rejections[name + ": " + r.rejection];
    }
    if (sampled && !r.rejected) {
      ++t.redone;
      Case fresh;  // nothing shared with the first run
      fresh.scenario = parse_scenario(c.yaml, "soak.yaml");
      const RunResult again = run_one(fresh, scheduler, true);
      if (again.json != r.json || again.trace != r.trace)
        r.violations.push_back({"determinism", "a second run differs"});
    }
    if (r.violations.empty()) continue;
    std::string file = fmt::format("{}/{}-{}.yaml", o.out, index, name);
    std::string comments;
    for (const Violation& v : r.violations) {
      ++t.violations[v.invariant];
      ++t.by_scheduler[name];
      comments += "# " + v.invariant + ": " + v.what + "\n";
    }
    {
      std::lock_guard lock(io);
      std::filesystem::create_directories(o.out);
      std::ofstream(file) << comments << yaml << "scheduler: " << name << "\n";
    }
    if (t.examples.size() < 20)
      t.examples.push_back(fmt::format("{}: {}: {}", file, r.violations.front().invariant,
                                       r.violations.front().what));
  }
}

int soak(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const unsigned threads = std::max(1u, o.threads);
  std::vector<Totals> totals(threads);
  std::atomic<std::uint64_t> next{0};
  std::mutex io;
  auto worker = [&](unsigned w) {
    for (std::uint64_t i; (i = next.fetch_add(1)) < o.scenarios;) {
      soak_one(i, o, totals[w], io);
      if ((i + 1) % 10000 == 0) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::lock_guard lock(io);
        std::cerr << fmt::format("courier_soak: {} scenarios started, {:.0f} s\n", i + 1, s);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < threads; ++w) pool.emplace_back(worker, w);
  for (std::thread& th : pool) th.join();
  Totals all;
  for (const Totals& t : totals) all.add(t);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::uint64_t violations = 0;
  std::cout << fmt::format(
      "courier_soak: {} scenarios (seed {}), {} runs ({} rejected as expected, {} re-run for "
      "determinism), {:.1f} s on {} thread{}\n",
      all.scenarios, o.seed, all.runs, all.rejected, all.redone, seconds, threads,
      threads == 1 ? "" : "s");
  for (const auto& [why, n] : all.rejections)
    std::cout << fmt::format("  rejected  {:<28} {}\n", why, n);
  for (const char* inv : kInvariants) {
    const std::uint64_t n = all.violations[inv];
    violations += n;
    std::cout << fmt::format("  invariant {:<12} {} violation{}\n", inv, n, n == 1 ? "" : "s");
  }
  for (const auto& [s, n] : all.by_scheduler)
    std::cout << fmt::format("  scheduler {:<12} {} violations\n", s, n);
  std::sort(all.examples.begin(), all.examples.end());
  for (std::size_t i = 0; i < all.examples.size() && i < 20; ++i)
    std::cout << "  " << all.examples[i] << '\n';
  if (violations != 0) std::cout << fmt::format("violating scenarios written to {}/\n", o.out);
  return violations == 0 ? 0 : 1;
}

}  // namespace
}  // namespace courier::soak

int main(int argc, char** argv) {
  courier::soak::Options o;
  CLI::App app{"courier_soak: random scenarios under every scheduler, invariants checked"};
  app.add_option("--scenarios", o.scenarios, "How many random scenarios")->capture_default_str();
  app.add_option("--seed", o.seed, "Seed of the scenario mix")->capture_default_str();
  app.add_option("--threads", o.threads, "Worker threads (results do not depend on it)")
      ->capture_default_str();
  app.add_option("--determinism-every", o.determinism_every,
                 "Re-run every Nth scenario and compare (0: never)")
      ->capture_default_str();
  app.add_option("--out", o.out, "Folder for violating scenarios (YAML, for courier run)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return courier::soak::soak(o);
  } catch (const std::exception& e) {
    std::cerr << "courier_soak: " << e.what() << '\n';
    return 2;
  }
}
