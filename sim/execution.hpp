// Execution: a deliberation schedule replayed over simulated time.
//
// The schedulers predict; this is where the prediction meets the world. One
// simulated processor runs deliberation slices, the robot moves one cell per
// kernel event, and every number the scheduler predicted is measured:
//
//   processor  optionally first runs 2-opt for `tour_improvement` seconds
//              (floor(t / exchange_cost) exchanges; the robot waits), then
//              re-plans the improved tour through the Replanner, then takes
//              the legs in order. Leg i's slice gets floor(allotment /
//              expansion_cost) A* expansions and ends when they are used or
//              the path is complete. Work-conserving: time a leg leaves
//              unused passes to the next, which starts at once. By default
//              the next keeps its own allotment (the prediction stays
//              unbiased); with `carry_over` it also inherits the unused
//              time, up to the scheduled cumulative deadline
//              D_i = T0 + delta_1 + ... + delta_i, and never less than its
//              own: max(delta_i, D_i - start) (faster tours, but the
//              prediction no longer accounts for them: it becomes
//              pessimistic, about +9% on standard worlds).
//   robot      starts leg i as soon as it has arrived at l_{i-1} and leg
//              i's deliberation has ended; follows the planned prefix at
//              speed v, then the fallback Navigator at the MotionModel's
//              unplanned speed, one event per cell.
//
// Invariants checked as it runs (violations are counted and described, and
// tests require none): the robot never enters a blocked cell or jumps, time
// never goes backwards, the processor never runs two slices at once, a leg's
// deliberation ends before the leg starts, every delivery is visited once.
//
// Equal-time events run in kind order (EventKind below), so a slice that
// ends at the instant the robot arrives lets it depart at once.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/grid_environment.hpp"
#include "sim/landmarks.hpp"
#include "sim/motion_model.hpp"
#include "sim/navigator.hpp"
#include "sim/path_planner.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace courier {

// Event kinds, in their order among events at the same instant.
enum class EventKind : int { slice_end = 0, depart = 1, move = 2 };
const char* to_string(EventKind kind);

inline constexpr double kUntilComplete = std::numeric_limits<double>::infinity();

// What a scheduler decided for one leg.
struct LegAllotment {
  double deliberation = 0;  // processor seconds; kUntilComplete: plan the path fully
  double predicted_begin = 0;
  double predicted_end = 0;
  // Start this leg's deliberation only once the robot stands at the leg's
  // start (the `greedy` baseline: no overlap of planning and motion).
  bool after_arrival = false;
};

struct DeliberationPlan {
  std::string scheduler;
  // Seconds of 2-opt over the deliveries after the first `prefix` legs
  // (start fixed at l_prefix), run once the prefix legs' slices are done:
  // Pr-II has prefix 0, Pr-III a prefix planned first.
  double tour_improvement = 0;
  std::size_t prefix = 0;
  // When the schedule predicts tour improvement to end (its last tour slice).
  double predicted_improvement_end = 0;
  // One per leg; past the prefix of an improving plan they are predictions
  // for the expected improved tour, replaced by the Replanner's.
  std::vector<LegAllotment> legs;
  double predicted_completion = 0;
  // The robot stays at l_0 until every leg's deliberation has ended (the
  // plan-first baseline).
  bool plan_all_first = false;
};

// Plans the legs after the prefix as they stand after tour improvement (leg
// distances d_ij, Manhattan); times are relative to the end of tour
// improvement. Called only when tour_improvement > 0.
using Replanner = std::function<DeliberationPlan(const std::vector<double>& leg_distances)>;

// Closed-loop rescheduling (the -cl schedulers): at each decision point, an
// arrival or the end of a path-planning slice, the execution says what it
// knows and a Rescheduler decides the open legs' allotments again. How is not
// the execution's business (sim/closed_loop.hpp re-solves Sched-1).
struct DecisionPoint {
  double now = 0;
  // Travel the robot has before it stands at the first open leg's start: the
  // rest of the leg it is on, then each planned leg it has not begun. Per
  // leg: cells still to go along its planned path, and the Manhattan
  // distance from where that path ends to the leg's goal (0 when complete).
  struct Travel {
    int planned_cells = 0;
    int unplanned_distance = 0;
  };
  std::vector<Travel> ahead;
  std::size_t first_open = 0;  // 0-based: the first leg whose planning is not over
  double work_done = 0;        // seconds it has been planned (its slice is under way), else 0
  std::vector<double> open_distances;  // Manhattan d of the open legs, in tour order
  // The open legs keep the given order (a Pr-III prefix, or a Pr-III that
  // plans the whole tour as given); else they are the improved tour's.
  bool given_order = false;
  // Pr-III before its tour improvement: the open legs are the prefix's, the
  // plan's `window` seconds of improvement follow their planning, and the
  // plan's `rest` seconds of tour follow the later of the robot's arrival at
  // the prefix's end and the improvement's. Both 0 otherwise.
  double window = 0;
  double rest = 0;
  // Processor seconds this decision costs the search under way before it
  // goes on or stops (a monitoring point: ExecutionConfig::monitoring_cost,
  // charged either way); 0 at other decisions.
  double monitoring = 0;
};
struct Decision {
  std::vector<double> allotments;  // per open leg: its total deliberation, work done included
  double predicted_completion = 0;
};
using Rescheduler = std::function<Decision(const DecisionPoint&)>;

struct ExecutionConfig {
  double speed = 1.0;            // v, cells per second on a planned path
  double expansion_cost = 0.01;  // seconds per A* expansion
  double exchange_cost = 0.05;   // seconds per 2-opt exchange (t0)
  MotionModel motion;            // unplanned travel
  NavigatorOptions navigator;
  bool carry_over = false;  // unused deliberation enlarges the next leg's allotment
  // Processor seconds a closed-loop decision at a slice its allotment
  // stopped costs (a monitoring point of pr1-dp, pr1-voc); the slice goes on after it.
  double monitoring_cost = 0;
  PathPlanner planner;  // each leg's anytime path search; empty: A* (astar_planner())
  // The world's landmark table, attached to the environment every search
  // gets (the planners that read one, sim/alt_planner.hpp); null: none.
  std::shared_ptr<const Landmarks> landmarks;
};

// Everything measured about one leg.
struct LegRecord {
  Cell from, to;
  int distance = 0;                // Manhattan d
  double scheduled_allotment = 0;  // what the plan gave
  double realised_allotment = 0;   // what the processor could give (work-conserving)
  double deliberation_start = 0, deliberation_end = 0;
  std::uint64_t expansions = 0;
  double monitoring = 0;  // processor seconds spent at monitoring points (in the slice)
  bool path_complete = false;
  int planned_cells = 0;   // moves along the planned prefix
  int fallback_cells = 0;  // moves by the navigator
  double predicted_begin = 0, predicted_end = 0;
  double begin = 0, end = 0;  // simulated
  bool started = false, finished = false;
  // Closed loop: the completion the decision at this leg's arrival predicted.
  std::optional<double> completion_predicted_at_end;
};

// One executed event, for traces and the stepper: one entry per kernel event.
struct TraceEntry {
  std::uint64_t number = 0;
  double time = 0;
  EventKind kind = EventKind::move;
  // The event's leg (1-based): the leg whose path planning ended (slice_end),
  // or the leg departed on or travelled (depart, move); 0 for the end of tour
  // improvement, which belongs to no leg.
  int leg = 0;
  Cell cell;           // robot position after the event
  std::string detail;  // for people, e.g. "leg 2 planned: 37 expansions, ..., complete"

  // What `detail` says, typed: `detail` is text for people, code reads these.
  // A slice_end ends either tour improvement or one leg's path planning.
  bool tour_improvement = false;   // slice_end: tour improvement ended
  std::uint64_t exchanges = 0;     // slice_end of tour improvement: 2-opt exchanges made
  int planned_leg = 0;             // slice_end of path planning: its leg (1-based); else 0
  double scheduled_allotment = 0;  // ... the leg's allotment (kUntilComplete: until complete)
  double realised_allotment = 0;   // ... what the processor gave it
  double slice_start = 0;          // slice_end: when the slice began
  double used = 0;                 // ... processor seconds it took (time - slice_start)
  std::uint64_t expansions = 0;    // ... A* expansions
  bool path_complete = false;      // ... its path is complete
  int path_cells = 0;              // depart: cells of the planned path to follow
  bool along_plan = false;         // move: along the planned path (else the fallback navigator)
  bool arrival = false;            // move: it reached the leg's delivery, which ends the leg
  // A closed-loop decision was taken at this event (the end of a path
  // slice, an arrival): the completion it predicts from here.
  bool decision = false;
  double predicted_completion = 0;
};

class Execution {
 public:
  // `world` must outlive the execution. The tour is world.deliveries in
  // their given order (possibly reordered by tour improvement). With a
  // rescheduler the run is closed-loop: the allotments of the legs not yet
  // planned are decided again at every decision point once any tour
  // improvement is over (carry_over is then ignored), and tour improvement
  // after a prefix (Pr-III) lasts until the robot really stands at l_prefix,
  // plus the wait the plan chose there, instead of a fixed time.
  Execution(const World& world, DeliberationPlan plan, ExecutionConfig config,
            Replanner replanner = nullptr, Rescheduler rescheduler = nullptr);
  Execution(const Execution&) = delete;
  Execution& operator=(const Execution&) = delete;

  // Runs one kernel event; false when the run is over.
  bool step();
  void run();
  // Called after every event (for traces); set before the first step.
  void set_trace(std::function<void(const TraceEntry&)> sink) { trace_ = std::move(sink); }

  bool done() const { return delivered_ == static_cast<int>(order_.size()); }
  const Simulation& simulation() const { return sim_; }
  double now() const { return sim_.now(); }
  Cell robot() const { return robot_; }
  int current_leg() const { return leg_; }  // 1-based; 0 before the first departure
  const std::vector<Cell>& tour() const { return order_; }
  const std::vector<LegRecord>& legs() const { return legs_; }
  const DeliberationPlan& plan() const { return plan_; }
  // The planned path of the leg being travelled (empty when none).
  const std::vector<Cell>& planned_path() const { return path_; }
  std::uint64_t tour_exchanges() const { return tour_exchanges_; }
  double simulated_completion() const {
    return !done() ? sim_.now() : legs_.empty() ? 0.0 : legs_.back().end;
  }
  const std::vector<std::string>& violations() const { return violations_; }
  // Closed loop: decisions taken so far (0 for an open-loop run).
  std::size_t decisions() const { return decisions_; }

 private:
  void start_tour_improvement();
  void improve(std::uint64_t budget);
  // Closed loop after a prefix: the improvement the plan had the robot wait
  // for at l_prefix (its predicted end past the predicted arrival).
  double planned_wait() const;
  void end_improvement_on_arrival();
  void finish_tour_improvement(std::vector<Cell> improved);
  // Leg records and processor deadlines for legs [first, k) from `allotments`
  // (indexed from `first`), with times relative to t0.
  void set_legs(std::size_t first, const std::vector<LegAllotment>& allotments, double t0);
  void start_slice(int leg);  // 0-based
  EventId schedule_slice_end(int leg);
  void end_slice(int leg);
  // Closed loop: a decision from the current state; the prediction it made,
  // or nothing when the run is open-loop or tour improvement is not over.
  std::optional<double> reschedule(double overhead = 0);
  DecisionPoint decision_point() const;
  // The first leg whose planning is not over: the slice under way, or the next.
  int first_open() const { return slicing_ >= 0 ? slicing_ : next_slice_; }
  // The slice under way gets `allotment` seconds in all instead (plus
  // `overhead` seconds of processor time, a monitoring point's).
  void resize_slice(double allotment, double overhead = 0);
  void arrive();
  void try_depart();
  void depart();
  void move();
  void violation(std::string what);
  // Traces an event: `entry`'s typed fields (leg included), with number, time and cell
  // filled in.
  void emit(EventKind kind, const std::string& detail, TraceEntry entry = {});

  const World* world_;
  DeliberationPlan plan_;
  ExecutionConfig config_;
  Replanner replanner_;
  Rescheduler rescheduler_;
  GridEnvironment env_;
  Simulation sim_;
  std::function<void(const TraceEntry&)> trace_;

  std::vector<Cell> order_;  // deliveries in tour order
  std::vector<LegRecord> legs_;
  std::vector<double> deadline_;            // cumulative processor deadlines D_i
  std::vector<std::vector<Cell>> planned_;  // per leg, once its slice has ended
  std::vector<bool> deliberated_;
  int next_slice_ = 0;  // next leg the processor will take
  bool processor_busy_ = false;
  // The path slice under way: its leg (-1: none), search and end event.
  int slicing_ = -1;
  std::unique_ptr<PathSearch> search_;
  EventId slice_event_{};
  bool stopping_ = false;  // the slice ends at its event: a monitoring point chose to stop
  std::size_t decisions_ = 0;
  std::uint64_t tour_exchanges_ = 0;
  bool improvement_pending_ = false;
  bool improving_ = false;
  double improvement_start_ = 0;
  EventId improvement_event_{};

  Cell robot_;
  int leg_ = 0;  // 1-based current leg; 0 = at l_0
  bool moving_ = false;
  int delivered_ = 0;
  std::vector<Cell> path_;  // planned prefix of the current leg
  std::size_t path_index_ = 0;
  std::optional<Navigator> navigator_;
  std::vector<bool> visited_;
  std::vector<std::string> violations_;
};

}  // namespace courier
