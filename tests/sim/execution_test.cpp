// Execution (sim/execution.hpp): the replay of a deliberation schedule, pinned
// by its contract (docs/model.md, "Simulation": work-conserving execution).
//
// Random part: small standard worlds (32..64 cells a side, p = 0.2, 3..12
// deliveries), every scheduler behind make_schedule (none, plan-first,
// greedy, pr1 with both profile forms, pr2 and pr3 with a TourProfile), with
// and without carry-over. Each run is checked against independent
// references: BFS for shortest lengths, a fresh A* for each leg's planned
// prefix and its cost to complete, the navigator run on its own for the
// unplanned rest, 2-opt run on its own for the tour improvement, and a replay
// of the trace for the robot's motion. Hand-made part: corridor worlds and
// the navigator's worked example, with event times worked out by hand.
#include "sim/execution.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/astar.hpp"
#include "planners/tour.hpp"
#include "planners/two_opt.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/bfs.hpp"
#include "sim/closed_loop.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/grid_environment.hpp"
#include "sim/navigator.hpp"
#include "sim/rng.hpp"
#include "sim/world_generator.hpp"

using namespace courier;
namespace sch = courier::scheduling;

namespace {

// Fewer instances under ASan/UBSan (tools/test sets the variable).
bool sanitized() {
  const char* flag = std::getenv("COURIER_SANITIZED");
  return flag != nullptr && std::string(flag) == "1";
}
int scaled(int count) { return sanitized() ? std::max(1, count / 5) : count; }

// One way to run a world: a scheduler, its profile's form, the carry-over
// rule, and the world's speed and planning cost.
struct Setup {
  std::string scheduler;
  bool piecewise = false;
  bool carry_over = false;
  double speed = 1;
  double expansion_cost = 0.3;
  double exchange_cost = 0.05;  // t0, seconds per 2-opt exchange
  MotionModel motion;

  std::string name() const {
    return scheduler + (piecewise ? "/piecewise" : "/paper") + (carry_over ? "/carry" : "");
  }
};

// The profiles of standard worlds at 0.3 s per expansion (the paper's form
// fitted to the calibration, and a convex subset of its breakpoints),
// rescaled to the setup's cost and speed.
sch::PathProfile profile_for(const Setup& s) {
  const double cost_scale = s.expansion_cost / 0.3;
  if (!s.piecewise) return sch::PathProfile::paper(1.0, 3.0, 0.94 * cost_scale, s.speed);
  std::vector<sch::Breakpoint> points{{0, 2.93},    {0.15, 2.415}, {0.3, 2.051}, {0.6, 1.745},
                                      {1.2, 1.368}, {2.4, 1.114},  {4.8, 1.052}, {9.6, 1.044}};
  for (auto& p : points) p = {p.x * cost_scale, p.y / s.speed};
  return sch::PathProfile::piecewise(points);
}

std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour) {
  std::vector<double> legs;
  for (Cell to : tour) legs.push_back(manhattan(start, to)), start = to;
  return legs;
}

// Open-tour length on Manhattan distances, from `start`.
double tour_length(Cell start, const std::vector<Cell>& tour) {
  double total = 0;
  for (double d : leg_distances(start, tour)) total += d;
  return total;
}

// The 2-opt problem the execution improves: l_prefix then the later deliveries.
struct SuffixTour {
  std::vector<Cell> cities;  // cities[0] = l_prefix
  DistanceMatrix d;
};

SuffixTour suffix_tour(Cell start, const std::vector<Cell>& tour, std::size_t prefix) {
  SuffixTour s;
  s.cities.push_back(prefix == 0 ? start : tour[prefix - 1]);
  s.cities.insert(s.cities.end(), tour.begin() + static_cast<std::ptrdiff_t>(prefix), tour.end());
  const int n = static_cast<int>(s.cities.size());
  s.d = DistanceMatrix::from(n, [&](int i, int j) { return manhattan(s.cities[i], s.cities[j]); });
  return s;
}

Tour identity(int n) {
  Tour t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = i;
  return t;
}

// The tour profile a run plans with: D* is the 2-opt local optimum of the
// world's initial open tour (a stand-in for the expected optimum).
sch::TourProfile tour_profile_for(const World& w, double exchange_cost) {
  const SuffixTour s = suffix_tour(w.start, w.deliveries, 0);
  TwoOpt<DistanceMatrix> opt(s.d, identity(s.d.size()), TourKind::open);
  opt.step(1'000'000);
  return sch::TourProfile(opt.best_length(), 0.29, exchange_cost);
}

// The traits of a setup's scheduler (scheduling/scheduler.hpp's table).
const sch::SchedulerTraits& traits_of(const std::string& name) {
  const sch::SchedulerTraits* t = sch::find_scheduler(name);
  REQUIRE(t != nullptr);
  return *t;
}

struct Run {
  Setup setup;
  sch::Schedule schedule;
  DeliberationPlan plan;
  ExecutionConfig config;
  std::vector<TraceEvent> trace;
  std::unique_ptr<Execution> execution;
  // Closed loop: every intermediate schedule, checked (problems described).
  int decisions = 0;
  std::vector<std::string> infeasible;
};

std::unique_ptr<Run> simulate(const World& w, const Setup& setup) {
  auto run = std::make_unique<Run>();
  run->setup = setup;
  const sch::PathProfile profile = profile_for(setup);
  const bool improves = traits_of(setup.scheduler).needs_tour_profile;
  std::optional<sch::TourProfile> tour;
  if (improves) tour = tour_profile_for(w, setup.exchange_cost);
  run->schedule =
      sch::make_schedule(setup.scheduler, profile, leg_distances(w.start, w.deliveries), tour);
  run->plan = deliberation_plan(run->schedule);  // the adapter the CLI uses
  run->config.speed = setup.speed;
  run->config.expansion_cost = setup.expansion_cost;
  run->config.exchange_cost = setup.exchange_cost;
  run->config.motion = setup.motion;
  run->config.carry_over = setup.carry_over;
  Replanner replanner;
  if (improves) replanner = sched1_replanner(profile);
  Rescheduler rescheduler;
  if (traits_of(setup.scheduler).closed_loop())
    rescheduler = [profile, speed = setup.speed, r = run.get()](const DecisionPoint& point) {
      const sch::RunState state = run_state(profile, speed, point);
      const sch::Schedule rest = rescheduled(profile, speed, point);
      ++r->decisions;
      if (!rest.legs.empty()) {
        const sch::PathProfile first = state.first_profile ? *state.first_profile
                                       : state.work_done > 0
                                           ? profile.after(state.work_done / state.open[0])
                                           : profile;
        if (auto problem = sch::check_feasible(rest, profile, first))
          r->infeasible.push_back(*problem);
      }
      if (!(rest.predicted_completion >= point.now))
        r->infeasible.push_back("predicts the end before now");
      return sched1_rescheduler(profile, speed)(point);
    };
  run->execution = std::make_unique<Execution>(w, run->plan, run->config, replanner, rescheduler);
  run->execution->set_trace([r = run.get()](const TraceEvent& e) { r->trace.push_back(e); });
  run->execution->run();
  return run;
}

// A small standard world with its speed, planning cost and motion model drawn too.
struct Instance {
  std::uint64_t seed;
  World world;
  double speed;
  double expansion_cost;
  double exchange_cost;
  MotionModel motion;
};

Instance instance(std::uint64_t seed) {
  Rng rng(seed);
  const int width = rng.between(32, 64), height = rng.between(32, 64);
  const int deliveries = rng.between(3, 12);
  Instance in{seed, random_world(width, height, kStandardDensity, deliveries, rng.next()),
              rng.below(3) == 0 ? 2.0 : 1.0, rng.below(2) == 0 ? 0.3 : 0.1,
              // cheap exchanges: Pr-III improves at l_0; dear ones: after a prefix
              rng.below(2) == 0 ? 0.05 : 2.0, MotionModel{}};
  if (rng.below(2) == 0) in.motion.wall_following_speed_factor = 0.5;  // price wall cells apart
  return in;
}

const std::vector<std::pair<std::string, bool>> kSchedulers{
    {"none", false},  {"plan-first", false}, {"greedy", false}, {"pr1", false}, {"pr1", true},
    {"pr2", false},   {"pr2", true},         {"pr3", false},    {"pr3", true},  {"pr1-cl", false},
    {"pr1-cl", true}, {"pr2-cl", false},     {"pr3-cl", false}};

// Calls f(instance, run) for every random world, scheduler and carry-over rule.
template <class F>
void for_each_run(F&& f) {
  const int worlds = scaled(40);
  for (int i = 0; i < worlds; ++i) {
    const Instance in = instance(0xC0FFEE + static_cast<std::uint64_t>(i));
    for (const auto& [scheduler, piecewise] : kSchedulers) {
      for (bool carry : {false, true}) {
        const Setup setup{scheduler,         piecewise,        carry,    in.speed,
                          in.expansion_cost, in.exchange_cost, in.motion};
        const auto run = simulate(in.world, setup);
        INFO("world seed ", in.seed, ", ", setup.name(), ", ", in.world.deliveries.size(),
             " deliveries, ", in.world.grid.width(), "x", in.world.grid.height());
        f(in, *run);
      }
    }
  }
}

bool improves(const Run& r, std::size_t k) {
  return r.plan.tour_improvement > 0 && k - r.plan.prefix > 1;
}

// The tour-improvement interval [start, end], from the legs and the trace.
struct Interval {
  double start = 0, end = 0;
};
std::optional<Interval> improvement_interval(const Run& r) {
  const Execution& e = *r.execution;
  if (!improves(r, e.tour().size())) return std::nullopt;
  Interval t;
  t.start = r.plan.prefix == 0 ? 0.0 : e.legs()[r.plan.prefix - 1].deliberation_end;
  int found = 0;
  for (const TraceEvent& entry : r.trace)
    if (entry.kind() == EventKind::slice_end && entry.detail.rfind("tour improvement", 0) == 0)
      t.end = entry.time, ++found;
  CHECK(found == 1);
  return t;
}

// The moves of leg i (0-based) in the trace, as cells entered.
std::vector<Cell> trace_moves(const Run& r, std::size_t i) {
  std::vector<Cell> cells;
  for (const TraceEvent& e : r.trace)
    if (e.kind() == EventKind::move && e.leg == static_cast<int>(i) + 1) cells.push_back(e.cell);
  return cells;
}

// Expansions a fresh A* needs to complete leg `from` -> `to`.
std::uint64_t expansions_to_complete(const GridEnvironment& env, Cell from, Cell to) {
  AStar<GridEnvironment> search(env, from, to);
  search.step(std::numeric_limits<std::uint64_t>::max());
  REQUIRE(search.outcome() == Outcome::complete);
  return search.work_done();
}

}  // namespace

TEST_CASE(
    "every scheduler's execution keeps its invariants: no violation, a permutation of the "
    "deliveries, free adjacent moves, monotone time, one slice at a time, planning before "
    "each leg, legs back to back") {
  std::map<std::string, std::pair<double, int>>
      error;  // per scheduler: sum of relative errors, runs
  int runs = 0, improved = 0, improved_after_prefix = 0;
  for_each_run([&](const Instance& in, const Run& r) {
    ++runs;
    if (improves(r, in.world.deliveries.size()))
      ++improved, improved_after_prefix += r.plan.prefix > 0;
    const World& w = in.world;
    const Execution& e = *r.execution;
    for (const std::string& v : e.violations()) FAIL_CHECK(v);
    CHECK(e.violations().empty());
    REQUIRE(e.done());
    // Closed loop: a decision at each decision point, every one feasible.
    for (const std::string& v : r.infeasible) FAIL_CHECK(v);
    CHECK(static_cast<std::size_t>(r.decisions) == e.decisions());
    if (traits_of(r.setup.scheduler).closed_loop() && !improves(r, w.deliveries.size()))
      CHECK(e.decisions() >= w.deliveries.size() - 1);
    // The final tour is a permutation of the deliveries.
    std::vector<Cell> tour = e.tour(), given = w.deliveries;
    std::sort(tour.begin(), tour.end());
    std::sort(given.begin(), given.end());
    CHECK(tour == given);
    // Replay the trace: adjacent free cells, time never backwards, numbers increasing.
    Cell at = w.start;
    double now = 0;
    std::uint64_t number = 0;
    std::size_t moves = 0;
    for (const TraceEvent& t : r.trace) {
      CHECK(t.time >= now);
      CHECK(t.number > number);
      now = t.time, number = t.number;
      if (t.kind() == EventKind::move) {
        CHECK(manhattan(at, t.cell) == 1);
        CHECK(w.grid.free(t.cell));
        at = t.cell;
        ++moves;
      } else {
        CHECK(t.cell == at);
      }
    }
    CHECK(at == e.tour().back());
    // The legs: from/to along the tour, each planned before it begins,
    // begun after the one before ended, and the processor one slice at a time.
    const std::vector<LegRecord>& legs = e.legs();
    REQUIRE(legs.size() == w.deliveries.size());
    const std::optional<Interval> improvement = improvement_interval(r);
    double processor = 0, robot = 0;
    std::size_t cells = 0;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const LegRecord& leg = legs[i];
      CHECK(leg.from == (i == 0 ? w.start : e.tour()[i - 1]));
      CHECK(leg.to == e.tour()[i]);
      CHECK(leg.started);
      CHECK(leg.finished);
      if (improvement && i == r.plan.prefix) {
        CHECK(improvement->start >= processor);
        CHECK(improvement->end >= improvement->start);
        processor = improvement->end;
      }
      CHECK(leg.deliberation_start >= processor);
      CHECK(leg.deliberation_end >= leg.deliberation_start);
      processor = leg.deliberation_end;
      CHECK(leg.deliberation_end <= leg.begin);
      CHECK(leg.begin >= robot);
      CHECK(leg.end >= leg.begin);
      robot = leg.end;
      cells += static_cast<std::size_t>(leg.planned_cells + leg.fallback_cells);
    }
    CHECK(moves == cells);
    CHECK(e.simulated_completion() == legs.back().end);
    CHECK(e.now() == legs.back().end);
    auto& [sum, count] = error[r.setup.name()];
    sum += (r.schedule.predicted_completion - e.simulated_completion()) / e.simulated_completion();
    ++count;
  });
  CHECK(runs == scaled(40) * 2 * static_cast<int>(kSchedulers.size()));
  // Figures for the notes: COURIER_EXECTEST_FIGURES=1 execution_test -tc='*invariants*'
  if (std::getenv("COURIER_EXECTEST_FIGURES") != nullptr) {
    std::printf("%d runs, %d with tour improvement, %d of them after a prefix\n", runs, improved,
                improved_after_prefix);
    for (const auto& [name, e] : error)
      std::printf("%-22s runs %3d  mean (predicted - simulated) / simulated %+7.2f%%\n",
                  name.c_str(), e.second, 100 * e.first / e.second);
  }
}

TEST_CASE(
    "execution is work-conserving: a slice runs min(allotment, time to complete), the processor "
    "never idles while a slice is due, and the robot departs the moment it has arrived and its "
    "leg is planned") {
  for_each_run([&](const Instance& in, const Run& r) {
    const World& w = in.world;
    const Execution& e = *r.execution;
    const GridEnvironment env(w.grid);
    const std::optional<Interval> improvement = improvement_interval(r);
    const bool greedy = traits_of(r.setup.scheduler).departs_after_arrival;
    const double cost = r.config.expansion_cost;
    double processor = 0, arrival = 0;
    for (std::size_t i = 0; i < e.legs().size(); ++i) {
      const LegRecord& leg = e.legs()[i];
      INFO("leg ", i + 1);
      if (improvement && i == r.plan.prefix) {
        CHECK(improvement->start == processor);
        processor = improvement->end;
      }
      // The processor takes the next slice at once (greedy: once the robot is there).
      CHECK(leg.deliberation_start == (greedy ? arrival : processor));
      CHECK(leg.deliberation_end - leg.deliberation_start ==
            doctest::Approx(static_cast<double>(leg.expansions) * cost).epsilon(1e-12));
      // min(allotment, time to complete), in whole expansions.
      const std::uint64_t full = expansions_to_complete(env, leg.from, leg.to);
      const double affordable = leg.allotted / cost;
      if (leg.path_complete) {
        CHECK(leg.expansions == full);
        CHECK(static_cast<double>(full) <= affordable * (1 + 1e-12) + 1e-6);
      } else {
        CHECK(leg.expansions < full);
        CHECK(static_cast<double>(leg.expansions) <= affordable * (1 + 1e-12) + 1e-6);
        CHECK(static_cast<double>(leg.expansions) + 1 > affordable - 1e-6);
      }
      // Departure at max(arrival at l_{i-1}, end of leg i's deliberation),
      // exactly; plan-first keeps the robot at l_0 until the last path is planned.
      const double planned =
          r.plan.plan_all_first && i == 0 ? e.legs().back().deliberation_end : leg.deliberation_end;
      CHECK(leg.begin == std::max(arrival, planned));
      processor = leg.deliberation_end;
      arrival = leg.end;
    }
  });
}

TEST_CASE(
    "realised allotments equal the scheduled ones without carry-over, and with it are the "
    "scheduled ones plus what earlier slices left, up to the cumulative deadline (open loop)") {
  for_each_run([&](const Instance& in, const Run& r) {
    // Closed loop decides allotments again as it goes and ignores carry-over.
    if (traits_of(r.setup.scheduler).closed_loop()) return;
    const Execution& e = *r.execution;
    const std::optional<Interval> improvement = improvement_interval(r);
    double deadline = 0;
    for (std::size_t i = 0; i < e.legs().size(); ++i) {
      const LegRecord& leg = e.legs()[i];
      INFO("leg ", i + 1);
      if (improvement && i == r.plan.prefix) deadline = improvement->end;
      deadline += leg.scheduled_allotment;
      if (!r.setup.carry_over) {
        CHECK(leg.allotted == leg.scheduled_allotment);
      } else {
        CHECK(leg.allotted >= leg.scheduled_allotment);
        if (std::isfinite(deadline))
          CHECK(leg.allotted == doctest::Approx(std::max(leg.scheduled_allotment,
                                                         deadline - leg.deliberation_start))
                                    .epsilon(1e-9));
      }
    }
    // Legs the schedule planned for the given tour keep its allotments;
    // after tour improvement they are Sched-1's for the improved tour's legs.
    const std::size_t first = improvement ? r.plan.prefix : e.legs().size();
    for (std::size_t i = 0; i < first; ++i)
      CHECK(e.legs()[i].scheduled_allotment == r.plan.legs[i].deliberation);
    if (improvement) {
      const std::vector<double> all = leg_distances(in.world.start, e.tour());
      const std::vector<double> rest(all.begin() + static_cast<std::ptrdiff_t>(first), all.end());
      const sch::Schedule replanned = sch::sched1(profile_for(r.setup), rest);
      for (std::size_t i = first; i < e.legs().size(); ++i) {
        CHECK(e.legs()[i].scheduled_allotment == replanned.legs[i - first].deliberation);
        CHECK(e.legs()[i].predicted_begin ==
              doctest::Approx(improvement->end + replanned.legs[i - first].begin));
      }
    }
  });
}

TEST_CASE(
    "none plans nothing, plan-first and greedy plan every path to its BFS length, and greedy "
    "never plans while the robot moves") {
  int checked = 0;
  for_each_run([&](const Instance& in, const Run& r) {
    const sch::SchedulerTraits& t = traits_of(r.setup.scheduler);
    if (!t.baseline) return;
    ++checked;
    const std::vector<LegRecord>& legs = r.execution->legs();
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const LegRecord& leg = legs[i];
      INFO("leg ", i + 1);
      if (!t.plans_until_complete) {  // none
        CHECK(leg.expansions == 0);
        CHECK(leg.planned_cells == 0);
        CHECK(leg.fallback_cells >= leg.distance);
      } else {
        CHECK(leg.path_complete);
        CHECK(leg.planned_cells == bfs_distance(in.world.grid, leg.from, leg.to));
        CHECK(leg.fallback_cells == 0);
      }
      if (t.departs_after_arrival)
        CHECK(leg.deliberation_start >= (i == 0 ? 0.0 : legs[i - 1].end));
    }
  });
  CHECK(checked == scaled(40) * 6);
}

TEST_CASE(
    "each leg follows A*'s planned prefix at v and then the navigator at the motion model's "
    "speed: unplanned legs take the navigator's time, fully planned ones shortest length / v") {
  for_each_run([&](const Instance& in, const Run& r) {
    const World& w = in.world;
    const GridEnvironment env(w.grid);
    const double v = r.config.speed;
    for (std::size_t i = 0; i < r.execution->legs().size(); ++i) {
      const LegRecord& leg = r.execution->legs()[i];
      INFO("leg ", i + 1);
      AStar<GridEnvironment> search(env, leg.from, leg.to);
      search.step(leg.expansions);
      std::vector<Cell> path = search.best_path();
      REQUIRE(!path.empty());
      REQUIRE(path.front() == leg.from);
      CHECK(leg.planned_cells == static_cast<int>(path.size()) - 1);
      const NavigatorRun nav = navigate(w.grid, path.back(), leg.to, NavigatorOptions{}, 1'000'000);
      REQUIRE(nav.arrived);
      CHECK(leg.fallback_cells == static_cast<int>(nav.steps));
      // The trace's cells are the planned prefix, then the navigator's path.
      std::vector<Cell> expected(path.begin() + 1, path.end());
      expected.insert(expected.end(), nav.path.begin() + 1, nav.path.end());
      CHECK(trace_moves(r, i) == expected);
      const double unplanned = r.config.motion.unplanned_time(nav.steps, nav.wall_steps, v);
      CHECK(leg.end - leg.begin ==
            doctest::Approx(static_cast<double>(leg.planned_cells) / v + unplanned).epsilon(1e-9));
      if (leg.expansions == 0)
        CHECK(leg.end - leg.begin == doctest::Approx(unplanned).epsilon(1e-9));
      if (leg.path_complete)
        CHECK(leg.end - leg.begin ==
              doctest::Approx(bfs_distance(w.grid, leg.from, leg.to) / v).epsilon(1e-9));
    }
  });
}

TEST_CASE(
    "tour improvement leaves a permutation no longer than the given tour, from 2-opt's exchanges "
    "within its time or a local optimum, and keeps the planned prefix") {
  int improved = 0, exchanged = 0;
  for_each_run([&](const Instance& in, const Run& r) {
    const Execution& e = *r.execution;
    if (!improves(r, e.tour().size())) {
      CHECK(e.tour() == in.world.deliveries);
      CHECK(e.tour_exchanges() == 0);
      return;
    }
    ++improved;
    const std::size_t prefix = r.plan.prefix;
    CHECK(std::equal(in.world.deliveries.begin(),
                     in.world.deliveries.begin() + static_cast<std::ptrdiff_t>(prefix),
                     e.tour().begin()));
    CHECK(tour_length(in.world.start, e.tour()) <=
          tour_length(in.world.start, in.world.deliveries));
    // An independent 2-opt on the same suffix, for the same number of exchanges.
    const SuffixTour s = suffix_tour(in.world.start, in.world.deliveries, prefix);
    TwoOpt<DistanceMatrix> reference(s.d, identity(s.d.size()), TourKind::open);
    const auto budget = static_cast<std::uint64_t>(
        std::floor(r.plan.tour_improvement / r.config.exchange_cost + 1e-6));
    reference.step(budget);
    CHECK(e.tour_exchanges() == reference.work_done());
    std::vector<Cell> expected(e.tour().begin(),
                               e.tour().begin() + static_cast<std::ptrdiff_t>(prefix));
    for (std::size_t k = 1; k < reference.best().size(); ++k)
      expected.push_back(s.cities[static_cast<std::size_t>(reference.best()[k])]);
    CHECK(e.tour() == expected);
    if (e.tour_exchanges() > 0) {
      ++exchanged;
    } else {  // no exchange: the given tour was already a 2-opt local optimum
      TwoOpt<DistanceMatrix> local(s.d, identity(s.d.size()), TourKind::open);
      CHECK(local.step(1) == Outcome::complete);
      CHECK(local.work_done() == 0);
    }
    const std::optional<Interval> t = improvement_interval(r);
    REQUIRE(t);
    CHECK(t->end - t->start ==
          doctest::Approx(static_cast<double>(e.tour_exchanges()) * r.config.exchange_cost)
              .epsilon(1e-12));
  });
  CHECK(improved > 0);
  CHECK(exchanged > 0);
}

TEST_CASE("two executions of the same inputs produce identical traces and leg records") {
  for (int i = 0; i < scaled(10); ++i) {
    const Instance in = instance(0xDE7E + static_cast<std::uint64_t>(i));
    for (const auto& [scheduler, piecewise] : kSchedulers) {
      const Setup setup{scheduler,         piecewise,        i % 2 == 1, in.speed,
                        in.expansion_cost, in.exchange_cost, in.motion};
      INFO(setup.name(), ", seed ", in.seed);
      const auto a = simulate(in.world, setup);
      const auto b = simulate(in.world, setup);
      REQUIRE(a->trace.size() == b->trace.size());
      for (std::size_t k = 0; k < a->trace.size(); ++k) {
        const TraceEvent &x = a->trace[k], &y = b->trace[k];
        CHECK(x.number == y.number);
        CHECK(x.time == y.time);
        CHECK(x.kind() == y.kind());
        CHECK(x.leg == y.leg);
        CHECK(x.cell == y.cell);
        CHECK(x.detail == y.detail);
      }
      for (std::size_t k = 0; k < a->execution->legs().size(); ++k) {
        const LegRecord &x = a->execution->legs()[k], &y = b->execution->legs()[k];
        CHECK(x.begin == y.begin);
        CHECK(x.end == y.end);
        CHECK(x.deliberation_end == y.deliberation_end);
        CHECK(x.expansions == y.expansions);
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Hand-made worlds with exact event times.

namespace {

// The corridor  S . . . . A  with B at x = 2:  S = (0,0), l_1 = A = (5,0),
// l_2 = B = (2,0). Every path is unique. A* on a corridor of d cells expands
// one cell per step and completes when it pops the goal: d + 1 expansions;
// after e < d expansions its best path reaches e cells, after d it reaches
// the goal (generated, not yet complete). Costs: 0.5 s
// per expansion, v = 1 (1 s a planned cell), unplanned 2 s a cell.
World corridor() {
  World w;
  w.grid = Grid(6, 1);
  w.start = {0, 0};
  w.deliveries = {{5, 0}, {2, 0}};
  return w;
}

ExecutionConfig slow_config() {
  ExecutionConfig c;
  c.speed = 1;
  c.expansion_cost = 0.5;
  c.exchange_cost = 1.0;
  c.motion.unplanned_speed_factor = 0.5;
  c.motion.wall_following_speed_factor = 0.5;  // wall cells 4 s
  return c;
}

DeliberationPlan hand_plan(std::vector<double> allotments, bool after_arrival = false) {
  DeliberationPlan p;
  for (double a : allotments) p.legs.push_back({a, 0, 0, after_arrival});
  return p;
}

struct LegTimes {
  double deliberation_start, deliberation_end;
  std::uint64_t expansions;
  bool complete;
  int planned, fallback;
  double begin, end;
};

void check_legs(const Execution& e, const std::vector<LegTimes>& want) {
  CHECK(e.violations().empty());
  REQUIRE(e.done());
  REQUIRE(e.legs().size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    INFO("leg ", i + 1);
    const LegRecord& got = e.legs()[i];
    CHECK(got.deliberation_start == want[i].deliberation_start);
    CHECK(got.deliberation_end == want[i].deliberation_end);
    CHECK(got.expansions == want[i].expansions);
    CHECK(got.path_complete == want[i].complete);
    CHECK(got.planned_cells == want[i].planned);
    CHECK(got.fallback_cells == want[i].fallback);
    CHECK(got.begin == want[i].begin);
    CHECK(got.end == want[i].end);
  }
  CHECK(e.simulated_completion() == want.back().end);
}

}  // namespace

TEST_CASE(
    "in a corridor a partial plan is followed then finished by the navigator, and the next "
    "slice starts the moment the last one ends") {
  // Leg 1: 2 s = 4 expansions, slice [0, 2], path to x = 4; departs at 2,
  // planned cells at 3, 4, 5, 6, one unplanned cell (2 s) to A at 8.
  // Leg 2: its slice starts at 2 with 10 s, completes after 4 expansions
  // [2, 4]; the robot departs at its arrival, 8, and drives 3 planned cells: 11.
  const World w = corridor();
  std::vector<TraceEvent> trace;
  Execution e(w, hand_plan({2.0, 10.0}), slow_config());
  e.set_trace([&](const TraceEvent& t) { trace.push_back(t); });
  e.run();
  check_legs(e, {{0, 2, 4, false, 4, 1, 2, 8}, {2, 4, 4, true, 3, 0, 8, 11}});
  std::vector<double> times;
  std::vector<EventKind> kinds;
  for (const TraceEvent& t : trace) times.push_back(t.time), kinds.push_back(t.kind());
  using K = EventKind;
  CHECK(times == std::vector<double>{2, 2, 3, 4, 4, 5, 6, 8, 8, 9, 10, 11});
  CHECK(kinds == std::vector<K>{K::slice_end, K::depart, K::move, K::slice_end, K::move, K::move,
                                K::move, K::move, K::depart, K::move, K::move, K::move});
  CHECK(trace[7].detail == "fallback");
  CHECK(trace[9].detail == "planned");
}

TEST_CASE(
    "in a corridor the time a complete path leaves unused goes to the next leg only with "
    "carry-over") {
  // Leg 1: 5 s = 10 expansions, completes after 6: slice [0, 3]; 5 planned cells, 3 -> 8.
  // Leg 2 (1 s scheduled) starts at 3. Without carry-over: 2 expansions
  // [3, 4], path to x = 3, then one unplanned cell: 8 -> 10 -> 12. With
  // carry-over: D_2 - 3 = 6 - 3 = 3 s, completes after 4 expansions [3, 5]: 8 -> 11.
  const World w = corridor();
  ExecutionConfig config = slow_config();
  {
    Execution e(w, hand_plan({5.0, 1.0}), config);
    e.run();
    check_legs(e, {{0, 3, 6, true, 5, 0, 3, 8}, {3, 4, 2, false, 2, 1, 8, 12}});
    CHECK(e.legs()[1].allotted == 1.0);
  }
  config.carry_over = true;
  {
    Execution e(w, hand_plan({5.0, 1.0}), config);
    e.run();
    check_legs(e, {{0, 3, 6, true, 5, 0, 3, 8}, {3, 5, 4, true, 3, 0, 8, 11}});
    CHECK(e.legs()[1].allotted == 3.0);
  }
}

TEST_CASE(
    "in a corridor plan-first plans every path before the robot leaves, greedy plans each leg "
    "only on arrival, and a plan of complete paths without either rule pipelines its slices") {
  const World w = corridor();
  // The real schedulers' plans, through the adapter the CLI uses.
  const sch::PathProfile profile = sch::PathProfile::paper(1, 3, 0.5, 1);
  const std::vector<double> legs = leg_distances(w.start, w.deliveries);
  const auto plan_of = [&](const char* scheduler) {
    return deliberation_plan(sch::make_schedule(scheduler, profile, legs, std::nullopt));
  };
  {
    Execution e(w, plan_of("plan-first"), slow_config());
    e.run();
    // Slices 0-3 and 3-5; the robot leaves at 5, when both paths are planned.
    check_legs(e, {{0, 3, 6, true, 5, 0, 5, 10}, {3, 5, 4, true, 3, 0, 10, 13}});
  }
  {
    Execution e(w, plan_of("greedy"), slow_config());
    e.run();
    check_legs(e, {{0, 3, 6, true, 5, 0, 3, 8}, {8, 10, 4, true, 3, 0, 10, 13}});
  }
  {
    Execution e(w, hand_plan({kUntilComplete, kUntilComplete}), slow_config());
    e.run();
    check_legs(e, {{0, 3, 6, true, 5, 0, 3, 8}, {3, 5, 4, true, 3, 0, 8, 11}});
  }
}

TEST_CASE(
    "an unplanned leg in the navigator's worked example takes its 7 moves, 5 of them wall "
    "following, and a fully planned one the 7 cells A* found after 11 expansions") {
  //     ..Ged     S = (2,3), G = (2,0). The navigator walks S -> H greedily,
  //     .###c     follows the wall a, b, c, d, e and leaves for G: greedy
  //     ..Hab     cells 2 s, wall cells 4 s: 2, 6, 10, 14, 18, 22, 24.
  //     ..S..     A* (ties toward larger g, then least id) expands S, H,
  // (1,2), (3,2), (1,3), (3,3), then (0,2), (0,1), (0,0), (1,0) and G: 11
  // expansions, 5.5 s; 7 planned cells from 5.5 to 12.5.
  World w;
  w.grid = Grid(5, 4);
  for (int x = 1; x <= 3; ++x) w.grid.set_blocked({x, 1}, true);
  w.start = {2, 3};
  w.deliveries = {{2, 0}};
  {
    std::vector<double> times;
    Execution e(w, hand_plan({0.0}), slow_config());
    e.set_trace([&](const TraceEvent& t) {
      if (t.kind() == EventKind::move) times.push_back(t.time);
    });
    e.run();
    check_legs(e, {{0, 0, 0, false, 0, 7, 0, 24}});
    CHECK(times == std::vector<double>{2, 6, 10, 14, 18, 22, 24});
  }
  {
    Execution e(w, hand_plan({kUntilComplete}), slow_config());
    e.run();
    check_legs(e, {{0, 5.5, 11, true, 7, 0, 5.5, 12.5}});
  }
}

TEST_CASE(
    "a plan with a prefix improves only the tour after it, once the prefix is planned, while "
    "the robot drives the prefix, and re-plans the improved legs") {
  // 8 x 8, no obstacles. l_1 = (1,0) is the prefix; the rest is given in a
  // bad order. Allotments 0, so legs are driven unplanned (2 s a cell).
  World w;
  w.grid = Grid(8, 8);
  w.start = {0, 0};
  w.deliveries = {{1, 0}, {7, 7}, {2, 0}, {6, 6}, {3, 0}};
  DeliberationPlan plan = hand_plan({0, 0, 0, 0, 0});
  plan.prefix = 1;
  plan.tour_improvement = 10.0;  // up to 10 exchanges at 1 s each
  std::vector<double> seen;
  Replanner replanner = [&](const std::vector<double>& legs) {
    seen = legs;
    return hand_plan(std::vector<double>(legs.size(), 0.25));
  };
  Execution e(w, plan, slow_config(), replanner);
  e.run();
  CHECK(e.violations().empty());
  REQUIRE(e.done());
  CHECK(e.tour().front() == Cell{1, 0});
  CHECK(e.tour_exchanges() >= 1);
  CHECK(tour_length(w.start, e.tour()) < tour_length(w.start, w.deliveries));
  const std::vector<double> all = leg_distances(w.start, e.tour());
  CHECK(seen == std::vector<double>(all.begin() + 1, all.end()));
  const double improved_at = static_cast<double>(e.tour_exchanges()) * 1.0;
  const LegRecord& first = e.legs()[0];
  CHECK(first.begin == 0);  // the robot does not wait for the improvement
  CHECK(first.end == 2);
  const LegRecord& second = e.legs()[1];
  CHECK(second.deliberation_start == improved_at);
  CHECK(second.scheduled_allotment == 0.25);
  CHECK(second.deliberation_end == improved_at);  // 0.25 s buys no expansion
  CHECK(second.begin == std::max(2.0, improved_at));
}

TEST_CASE(
    "without carry-over a leg keeps its own finite allotment after a fully planned leg and "
    "when it plans only on arrival") {
  const World w = corridor();
  {  // leg 2 after an until-complete leg: 1 s, 2 expansions, not the whole path.
    Execution e(w, hand_plan({kUntilComplete, 1.0}), slow_config());
    e.run();
    check_legs(e, {{0, 3, 6, true, 5, 0, 3, 8}, {3, 4, 2, false, 2, 1, 8, 12}});
    CHECK(e.legs()[1].allotted == 1.0);
  }
  {  // after arrival: each slice gets its 1.5 s (3 expansions) whatever the clock says.
    // Leg 1 [0, 1.5], 3 cells planned 1.5 -> 4.5, 2 unplanned -> 8.5.
    // Leg 2 [8.5, 10]: 3 expansions generate the goal (not yet complete), so
    // all 3 cells are planned: 10 -> 13.
    Execution e(w, hand_plan({1.5, 1.5}, true), slow_config());
    e.run();
    check_legs(e, {{0, 1.5, 3, false, 3, 2, 1.5, 8.5}, {8.5, 10, 3, false, 3, 0, 10, 13}});
    CHECK(e.legs()[1].allotted == 1.5);
  }
}

TEST_CASE("a world without deliveries is done at time zero") {
  World w;
  w.grid = Grid(3, 3);
  w.start = {1, 1};
  Execution e(w, hand_plan({}), slow_config());
  CHECK(e.done());
  e.run();
  CHECK(e.violations().empty());
  CHECK(e.simulated_completion() == 0);
}

TEST_CASE("a plan whose length differs from the tour is rejected") {
  const World w = corridor();
  CHECK_THROWS_AS(Execution(w, hand_plan({1.0}), slow_config()), std::invalid_argument);
}
