// The production closed loop under the execution's invariants: the
// reschedulers `run`, `compare` and `step` use (rescheduler_for in
// tools/runs/planning.hpp: expected-use pricing for pr1-cl, pr1-dp and
// pr1-voc, the monitors, pr2-cl and pr3-cl with their given-order prefix),
// on random standard worlds and planning costs, through the checks of
// tests/sim/execution_test.cpp (which drives a rescheduler of its own).
//
// Each run is made twice: as prepare_run makes it, and with the same
// rescheduler wrapped to record every decision point and decision; the two
// traces must be the same bytes, so what is checked is the production run.
// Every decision point is then compared with one reconstructed from the
// trace alone (the time, the slices ended, the search under way and its
// work, the robot's travel ahead, the open legs), the events carrying a
// decision with the decision rule of docs/model.md ("Closed loop"), and each
// traced prediction with the decision's.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/astar.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/bfs.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/grid_environment.hpp"
#include "sim/navigator.hpp"
#include "sim/rng.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/runs/trace_record.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

using namespace courier;

bool sanitized() {
  const char* flag = std::getenv("COURIER_SANITIZED");
  return flag != nullptr && std::string(flag) == "1";
}
int scaled(int count) { return sanitized() ? std::max(1, count / 5) : count; }

const std::vector<std::string> kClosedLoops{"pr1-cl", "pr1-dp", "pr1-voc", "pr2-cl", "pr3-cl"};

// A random standard world and planning regime for `scheduler`: 32..64 cells
// a side, 3..12 deliveries, 0.15, 0.3 or 0.9 s an expansion, speed 1 or 2,
// sometimes a monitoring cost, carry-over (which the closed loop ignores), or
// slow tour improvement (where Pr-III plans a prefix).
std::string scenario_text(const std::string& scheduler, std::uint64_t seed) {
  Rng rng(seed);
  const int width = rng.between(32, 64), height = rng.between(32, 64);
  const int deliveries = rng.between(3, 12);
  const double costs[] = {0.15, 0.3, 0.9};
  const double cost = costs[rng.below(3)];
  const double speed = rng.below(3) == 0 ? 2.0 : 1.0;
  const double monitoring = rng.below(3) == 0 ? 0.05 : 0.0;
  const bool carry = rng.below(4) == 0;
  const double exchange = rng.below(2) == 0 ? 50.0 : 0.05;
  return "name: cl\nseed: " + std::to_string(seed) + "\nworld: {width: " + std::to_string(width) +
         ", height: " + std::to_string(height) +
         ", obstacle_density: 0.2}\ndeliveries: " + std::to_string(deliveries) +
         "\nrobot: {speed: " + std::to_string(speed) +
         "}\nplanning: {expansion_cost: " + std::to_string(cost) +
         ", exchange_cost: " + std::to_string(exchange) +
         ", monitoring_cost: " + std::to_string(monitoring) +
         ", carry_over: " + (carry ? "true" : "false") + "}\nscheduler: " + scheduler + "\n";
}

// One decision as the rescheduler saw it, and where in the trace it fell
// (the number of trace entries emitted before it).
struct Recorded {
  DecisionPoint point;
  Decision decision;
  std::size_t position = 0;
};

struct ClosedLoopRun {
  std::unique_ptr<PreparedRun> prepared;
  DeliberationPlan plan;  // the plan the execution started from
  ExecutionConfig config;
  std::unique_ptr<Execution> execution;  // with the recording rescheduler
  std::vector<TraceEvent> trace;
  std::vector<std::vector<Cell>> departed_paths;  // per leg, the path it departed on
  std::vector<std::string> records;               // the --trace lines (JSON)
  std::vector<Recorded> decisions;
};

// The execution prepare_run builds, as it builds it (tools/runs/prepared_run.cpp).
ExecutionConfig config_of(const Scenario& s) {
  ExecutionConfig c;
  c.speed = s.speed;
  c.expansion_cost = s.expansion_cost;
  c.exchange_cost = s.exchange_cost;
  c.motion = s.motion;
  c.carry_over = s.carry_over;
  c.monitoring_cost = s.monitoring_cost;
  c.planner = find_path_planner(s.planner)->make;
  return c;
}

std::vector<std::string> production_trace(PreparedRun& run) {
  std::vector<std::string> lines;
  run.execution->set_trace([&](const TraceEvent& t) {
    for (const Json& j : trace_records(t)) lines.push_back(j.dump());
  });
  run.execution->run();
  return lines;
}

std::unique_ptr<ClosedLoopRun> simulate(const std::string& text) {
  auto r = std::make_unique<ClosedLoopRun>();
  r->prepared = prepare_run(parse_scenario(text, "cl.yaml"));
  const Scenario& s = r->prepared->scenario;
  r->plan = deliberation_plan(r->prepared->schedule);
  r->config = config_of(s);
  Rescheduler production = rescheduler_for(r->prepared->resolved);
  REQUIRE(production);
  Rescheduler recording = [production, r = r.get()](const DecisionPoint& point) {
    const Decision d = production(point);
    r->decisions.push_back({point, d, r->trace.size()});
    return d;
  };
  r->execution = std::make_unique<Execution>(r->prepared->world, r->plan, r->config,
                                             replanner_for(r->prepared->resolved), recording);
  r->departed_paths.resize(r->prepared->world.deliveries.size());
  r->execution->set_trace([r = r.get()](const TraceEvent& t) {
    r->trace.push_back(t);
    if (t.kind() == EventKind::depart)
      r->departed_paths[static_cast<std::size_t>(t.leg - 1)] = r->execution->planned_path();
    for (const Json& j : trace_records(t)) r->records.push_back(j.dump());
  });
  r->execution->run();
  return r;
}

template <class F>
void for_each_run(F&& f) {
  const int worlds = scaled(30);
  for (int i = 0; i < worlds; ++i)
    for (const std::string& scheduler : kClosedLoops) {
      const std::string text = scenario_text(scheduler, 0xC105ED + static_cast<std::uint64_t>(i));
      CAPTURE(text);
      const auto run = simulate(text);
      f(*run);
    }
}

// Tour improvement runs (and the open legs wait for it) when the plan has
// some and more than one delivery follows its prefix.
bool improves(const ClosedLoopRun& r) {
  return r.plan.tour_improvement > 0 && r.plan.legs.size() - r.plan.prefix > 1;
}

bool path_slice(const TraceEvent& t) {
  return t.kind() == EventKind::slice_end && !std::holds_alternative<TourSliceEnd>(t.payload);
}

// Expansions a fresh A* needs to complete leg `from` -> `to`.
std::uint64_t expansions_to_complete(const GridEnvironment& env, Cell from, Cell to) {
  AStar<GridEnvironment> search(env, from, to);
  search.step(std::numeric_limits<std::uint64_t>::max());
  REQUIRE(search.outcome() == Outcome::complete);
  return search.work_done();
}

}  // namespace

TEST_CASE("the production closed loop's trace is the one prepare_run's execution writes") {
  for_each_run([](const ClosedLoopRun& r) {
    auto again = prepare_run(r.prepared->scenario);
    CHECK(production_trace(*again) == r.records);
    CHECK(again->execution->decisions() == r.execution->decisions());
  });
}

TEST_CASE(
    "the production closed loop keeps the execution's invariants: no violation, every delivery "
    "once, free adjacent moves, monotone time, one slice at a time, planning before each leg, "
    "work-conserving slices, A*'s prefix then the navigator") {
  for_each_run([](const ClosedLoopRun& r) {
    const World& w = r.prepared->world;
    const Execution& e = *r.execution;
    const GridEnvironment env(w.grid);
    for (const std::string& v : e.violations()) FAIL_CHECK(v);
    REQUIRE(e.done());
    std::vector<Cell> tour = e.tour(), given = w.deliveries;
    std::sort(tour.begin(), tour.end());
    std::sort(given.begin(), given.end());
    CHECK(tour == given);
    // The trace: adjacent free cells, time never backwards, numbers increasing.
    Cell at = w.start;
    double now = 0;
    std::uint64_t number = 0;
    std::size_t moves = 0;
    std::optional<TraceEvent> improvement;
    for (const TraceEvent& t : r.trace) {
      CHECK(t.time >= now);
      CHECK(t.number > number);
      now = t.time, number = t.number;
      if (t.kind() == EventKind::move) {
        CHECK(manhattan(at, t.cell) == 1);
        CHECK(w.grid.free(t.cell));
        at = t.cell, ++moves;
      } else {
        CHECK(t.cell == at);
      }
      if (t.kind() == EventKind::slice_end && std::holds_alternative<TourSliceEnd>(t.payload)) {
        CHECK_FALSE(improvement);
        improvement = t;
      }
    }
    CHECK(at == e.tour().back());
    CHECK(improvement.has_value() == improves(r));
    // The legs: along the tour, the processor one slice at a time and never
    // idle while a slice is due, each slice min(allotment, time to complete)
    // in whole expansions (plus its monitoring points), each leg departing
    // at the later of its plan's end and the robot's arrival.
    const double cost = r.config.expansion_cost;
    double processor = 0, arrival = 0;
    std::size_t cells = 0;
    for (std::size_t i = 0; i < e.legs().size(); ++i) {
      const LegRecord& leg = e.legs()[i];
      CAPTURE(i + 1);
      CHECK(leg.from == (i == 0 ? w.start : e.tour()[i - 1]));
      CHECK(leg.to == e.tour()[i]);
      CHECK((leg.started && leg.finished));
      if (improvement && i == r.plan.prefix) {
        CHECK(std::get<TourSliceEnd>(improvement->payload).start == processor);
        processor = improvement->time;
      }
      CHECK(leg.deliberation_start == processor);
      CHECK(leg.deliberation_end - leg.deliberation_start ==
            doctest::Approx(static_cast<double>(leg.expansions) * cost + leg.monitoring)
                .epsilon(1e-9));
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
      CHECK(leg.begin == std::max(arrival, leg.deliberation_end));
      CHECK(leg.end >= leg.begin);
      processor = leg.deliberation_end, arrival = leg.end;
      cells += static_cast<std::size_t>(leg.planned_cells + leg.fallback_cells);
      // Motion: A*'s best path after the leg's expansions, then the navigator.
      AStar<GridEnvironment> search(env, leg.from, leg.to);
      search.step(leg.expansions);
      const std::vector<Cell> path = search.best_path();
      REQUIRE(!path.empty());
      CHECK(r.departed_paths[i] == path);
      CHECK(leg.planned_cells == static_cast<int>(path.size()) - 1);
      const NavigatorRun nav = navigate(w.grid, path.back(), leg.to, NavigatorOptions{}, 1'000'000);
      REQUIRE(nav.arrived);
      CHECK(leg.fallback_cells == static_cast<int>(nav.steps));
      const double v = r.config.speed;
      CHECK(leg.end - leg.begin ==
            doctest::Approx(static_cast<double>(leg.planned_cells) / v +
                            r.config.motion.unplanned_time(nav.steps, nav.wall_steps, v))
                .epsilon(1e-9));
      if (leg.path_complete)
        CHECK(leg.end - leg.begin ==
              doctest::Approx(bfs_distance(w.grid, leg.from, leg.to) / v).epsilon(1e-9));
    }
    CHECK(moves == cells);
    CHECK(e.simulated_completion() == e.legs().back().end);
  });
}

namespace {

// The decision point at `d`'s place in the trace, from the trace alone: how
// many path slices had ended, the slice under way and its work (its time so
// far less the monitoring points it paid, one per decision inside it), the
// robot's travel ahead (the rest of the leg it is on along the path it
// departed on, then each planned leg it has not begun), and the open legs
// (the prefix alone while tour improvement is pending).
DecisionPoint reconstructed(const ClosedLoopRun& r, std::size_t j, const std::vector<bool>& own) {
  const std::vector<TraceEvent>& trace = r.trace;
  const World& w = r.prepared->world;
  const Recorded& d = r.decisions[j];
  // The events before it, and for a traced decision its own event (which
  // the execution emits once it has decided).
  const std::size_t seen = own[j] ? d.position + 1 : d.position;
  DecisionPoint p;
  p.now = d.point.now;
  std::size_t slices = 0, departs = 0, arrivals = 0, along = 0;
  bool improved = false;
  Cell robot = w.start;
  for (std::size_t k = 0; k < seen; ++k) {
    const TraceEvent& t = trace[k];
    if (path_slice(t)) ++slices;
    if (t.kind() == EventKind::slice_end && std::holds_alternative<TourSliceEnd>(t.payload))
      improved = true;
    if (t.kind() == EventKind::depart) ++departs, along = 0;
    if (t.kind() == EventKind::move) {
      robot = t.cell;
      along += std::get<Move>(t.payload).along_plan ? 1 : 0;
      arrivals += t.arrival() != nullptr ? 1 : 0;
    }
  }
  const std::size_t k = w.deliveries.size();
  const bool pending = improves(r) && !improved;
  const std::vector<Cell>& order = pending ? w.deliveries : r.execution->tour();
  auto from = [&](std::size_t i) { return i == 0 ? w.start : order[i - 1]; };
  p.first_open = slices;
  // The slice under way: the next leg's, once it has begun.
  if (slices < k) {
    double start = -1;
    for (const TraceEvent& t : trace)
      if (path_slice(t) && t.leg == static_cast<int>(slices) + 1)
        start = std::get<PathSliceEnd>(t.payload).start;
    int inside = 0;  // decisions inside this slice before this one, untraced
    for (std::size_t i = 0; i < j; ++i)
      inside += r.decisions[i].point.first_open == slices && !own[i] ? 1 : 0;
    if (start >= 0 && start < p.now)
      p.work_done = p.now - start - inside * r.config.monitoring_cost;
  }
  if (departs > arrivals) {  // on leg `departs`, a move under way
    const std::size_t on = departs - 1;
    const std::vector<Cell>& path = r.departed_paths[on];
    // The execution's convention (sim/execution.cpp, decision_point): a move
    // under way along the plan counts as made; one by the navigator counts
    // from the cell the robot left.
    const std::size_t made = along + (along + 1 < path.size() ? 1 : 0);
    DecisionPoint::Travel rest;
    if (made + 1 < path.size()) {
      rest.planned_cells = static_cast<int>(path.size() - 1 - made);
      rest.unplanned_distance = manhattan(path.back(), order[on]);
    } else {
      rest.unplanned_distance = manhattan(robot, order[on]);
    }
    p.ahead.push_back(rest);
  }
  for (std::size_t i = departs; i < slices && i < k; ++i) {
    const std::vector<Cell>& path = r.departed_paths[i];
    p.ahead.push_back({static_cast<int>(path.size()) - 1, manhattan(path.back(), order[i])});
  }
  const std::size_t open_end = pending ? r.plan.prefix : k;
  for (std::size_t i = slices; i < open_end; ++i)
    p.open_distances.push_back(manhattan(from(i), order[i]));
  p.given_order = slices < r.plan.prefix;
  if (pending) {
    p.window = r.plan.tour_improvement;
    p.rest = r.plan.predicted_completion - std::max(r.plan.predicted_improvement_end,
                                                    r.plan.legs[r.plan.prefix - 1].predicted_end);
  }
  return p;
}

// The events at which docs/model.md's closed loop decides, from the trace:
// every end of a path slice and every arrival but the last, and the end of
// tour improvement; while improvement is pending (Pr-III's prefix), only
// while a prefix leg's planning is not over.
std::vector<bool> decision_events(const ClosedLoopRun& r) {
  std::vector<bool> decides(r.trace.size(), false);
  const std::size_t k = r.prepared->world.deliveries.size();
  std::size_t slices = 0, arrivals = 0;
  bool improved = false;
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    const TraceEvent& t = r.trace[i];
    if (path_slice(t)) ++slices;
    if (t.kind() == EventKind::move && t.arrival() != nullptr) ++arrivals;
    if (t.kind() == EventKind::slice_end && std::holds_alternative<TourSliceEnd>(t.payload))
      improved = true;
    const bool point =
        t.kind() == EventKind::slice_end || (t.kind() == EventKind::move && t.arrival() != nullptr);
    const bool pending = improves(r) && !improved;
    decides[i] = point && arrivals < k && !(pending && slices >= r.plan.prefix);
  }
  return decides;
}

// Per recorded decision: whether it is the one its event traces (the last
// decision before that event is emitted, at its time); the others were
// taken inside a slice, where its allotment ran out.
std::vector<bool> traced_decisions(const ClosedLoopRun& r, const std::vector<bool>& traced) {
  std::vector<bool> own(r.decisions.size(), false);
  for (std::size_t j = 0; j < r.decisions.size(); ++j) {
    const std::size_t at = r.decisions[j].position;
    const bool last = j + 1 == r.decisions.size() || r.decisions[j + 1].position != at;
    own[j] =
        last && at < r.trace.size() && traced[at] && r.trace[at].time == r.decisions[j].point.now;
  }
  return own;
}

}  // namespace

TEST_CASE(
    "the closed loop decides exactly where the model says, at the points the trace shows, and "
    "each traced predicted_completion is its decision's") {
  int traced_count = 0, untraced = 0, monitored = 0, prefixed = 0;
  for_each_run([&](const ClosedLoopRun& r) {
    const std::vector<bool> traced = decision_events(r);
    // The events that carry a decision are the model's, in the trace and in
    // its JSON lines (an arrival's move line is followed by its arrival line).
    std::size_t line = 0;
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      const TraceEvent& t = r.trace[i];
      CAPTURE(i);
      CHECK(t.predicted_completion().has_value() == traced[i]);
      REQUIRE(line < r.records.size());
      CHECK((r.records[line].find("\"predicted_completion\"") != std::string::npos) == traced[i]);
      line += t.kind() == EventKind::move && t.arrival() != nullptr ? 2 : 1;
    }
    CHECK(line == r.records.size());
    // Every decision the rescheduler took, traced or inside a slice.
    CHECK(r.decisions.size() == r.execution->decisions());
    const std::vector<bool> own = traced_decisions(r, traced);
    std::size_t matched = 0;
    for (std::size_t j = 0; j < r.decisions.size(); ++j) {
      const Recorded& d = r.decisions[j];
      if (own[j]) {
        // The traced prediction is this decision's, exactly.
        ++matched, ++traced_count;
        CHECK(r.trace[d.position].predicted_completion() == d.decision.predicted_completion);
      } else {
        // Inside a slice: its allotment ran out short of a complete path.
        ++untraced;
        CHECK(d.point.work_done >= 0);
        CHECK(std::abs(d.point.work_done / r.config.expansion_cost -
                       std::round(d.point.work_done / r.config.expansion_cost)) < 1e-6);
      }
      const DecisionPoint want = reconstructed(r, j, own);
      CAPTURE(d.point.now);
      CHECK(d.point.now == want.now);
      CHECK(d.point.first_open == want.first_open);
      CHECK(d.point.work_done == doctest::Approx(want.work_done).epsilon(1e-9));
      REQUIRE(d.point.ahead.size() == want.ahead.size());
      for (std::size_t a = 0; a < want.ahead.size(); ++a) {
        CHECK(d.point.ahead[a].planned_cells == want.ahead[a].planned_cells);
        CHECK(d.point.ahead[a].unplanned_distance == want.ahead[a].unplanned_distance);
      }
      CHECK(d.point.open_distances == want.open_distances);
      CHECK(d.point.given_order == want.given_order);
      CHECK(d.point.window == want.window);
      CHECK(d.point.rest == doctest::Approx(want.rest).epsilon(1e-12));
      // The decision: an allotment per open leg, never less than the work
      // the search under way has done, and a completion not before now plus
      // the robot's travel at v on the tour as it stands (no leg is shorter
      // than its Manhattan distance).
      REQUIRE(d.decision.allotments.size() == d.point.open_distances.size());
      for (const double a : d.decision.allotments) CHECK((a >= 0 && std::isfinite(a)));
      if (!d.decision.allotments.empty())
        CHECK(d.decision.allotments.front() >= d.point.work_done * (1 - 1e-12));
      CHECK(std::isfinite(d.decision.predicted_completion));
      double travel = 0;
      for (const DecisionPoint::Travel& t : d.point.ahead)
        travel += t.planned_cells + t.unplanned_distance;
      for (const double open : d.point.open_distances) travel += open;
      if (d.point.window == 0)
        CHECK(d.decision.predicted_completion >=
              (d.point.now + travel / r.config.speed) * (1 - 1e-12));
      monitored += d.point.work_done > 0;
      prefixed += d.point.window > 0;
    }
    CHECK(matched == static_cast<std::size_t>(std::count(traced.begin(), traced.end(), true)));
    // An arrival's decision is the leg record's.
    for (const TraceEvent& t : r.trace)
      if (t.kind() == EventKind::move && t.arrival() != nullptr &&
          t.predicted_completion().has_value())
        CHECK(
            r.execution->legs()[static_cast<std::size_t>(t.leg - 1)].completion_predicted_at_end ==
            t.predicted_completion());
  });
  // The runs reach every kind of decision point.
  MESSAGE(traced_count, " decisions traced, ", untraced, " inside a slice (untraced), ", monitored,
          " with a search under way, ", prefixed, " in a Pr-III prefix");
  CHECK(untraced > 0);
  CHECK(monitored > 0);
  CHECK(prefixed > 0);
}
