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
// Equal-time events run in kind order (sim/event_kind.hpp). The pieces
// have headers of their own: the plan (sim/execution_plan.hpp), the costs
// (sim/execution_config.hpp), the processor's state
// (sim/processor_state.hpp), the robot's travel (sim/robot_motion.hpp), the
// closed loop's decision point (sim/decision_point.hpp), what is measured
// per leg (sim/leg_record.hpp) and per event (sim/trace_event.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/decision_point.hpp"
#include "sim/event_kind.hpp"
#include "sim/execution_config.hpp"
#include "sim/execution_plan.hpp"
#include "sim/grid_environment.hpp"
#include "sim/leg_record.hpp"
#include "sim/processor_state.hpp"
#include "sim/robot_motion.hpp"
#include "sim/simulation.hpp"
#include "sim/trace_event.hpp"
#include "sim/world.hpp"

namespace courier {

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
  // Called after every event that has a trace record (for traces); set
  // before the first step. Without one, no record is built.
  void set_trace(std::function<void(const TraceEvent&)> sink) { trace_ = std::move(sink); }

  bool done() const { return delivered_ == static_cast<int>(order_.size()); }
  const Simulation& simulation() const { return sim_; }
  double now() const { return sim_.now(); }
  Cell robot() const { return robot_.position(); }
  int current_leg() const { return leg_; }  // 1-based; 0 before the first departure
  const std::vector<Cell>& tour() const { return order_; }
  const std::vector<LegRecord>& legs() const { return legs_; }
  const DeliberationPlan& plan() const { return plan_; }
  // The planned path of the leg being travelled (empty when none).
  const std::vector<Cell>& planned_path() const { return robot_.path(); }
  std::uint64_t tour_exchanges() const { return tour_exchanges_; }
  double simulated_completion() const {
    return !done() ? sim_.now() : legs_.empty() ? 0.0 : legs_.back().end;
  }
  const std::vector<std::string>& violations() const { return violations_; }
  // Closed loop: decisions taken so far (0 for an open-loop run).
  std::size_t decisions() const { return decisions_; }

 private:
  // The processor: tour improvement.
  void start_tour_improvement();
  void improve(std::uint64_t budget);
  // Closed loop after a prefix: the improvement the plan had the robot wait
  // for at l_prefix (its predicted end past the predicted arrival).
  double planned_wait() const;
  void end_improvement_on_arrival();
  void finish_tour_improvement(std::vector<Cell> improved);
  // The processor: path planning. Leg records and processor deadlines for
  // legs [first, k) from `allotments` (indexed from `first`), with times
  // relative to t0.
  void set_legs(std::size_t first, const std::vector<LegAllotment>& allotments, double t0);
  void start_slice(int leg);  // 0-based
  EventId schedule_slice_end(int leg);
  void on_slice_end(int leg);
  void end_slice(int leg);
  // The slice under way gets `allotment` seconds in all instead (plus
  // `overhead` seconds of processor time, a monitoring point's).
  void resize_slice(double allotment, double overhead = 0);
  ProcessorSlicing* slicing() { return std::get_if<ProcessorSlicing>(&processor_); }
  const ProcessorSlicing* slicing() const { return std::get_if<ProcessorSlicing>(&processor_); }
  bool processor_idle() const { return std::holds_alternative<ProcessorIdle>(processor_); }
  // The first leg whose planning is not over: the slice under way, or the next.
  int first_open() const { return slicing() != nullptr ? slicing()->leg : next_slice_; }

  // Closed loop: a decision from the current state; the prediction it made,
  // or nothing when the run is open-loop or tour improvement is not over.
  std::optional<double> reschedule(double overhead = 0);
  DecisionPoint decision_point() const;

  // The robot.
  void arrive();
  void try_depart();
  void depart();
  void move();
  void on_move(RobotMotion::Step step);

  void violation(std::string what);
  // Traces an event of leg `leg` (number, time and cell filled in). Callers
  // build the record only when tracing().
  bool tracing() const { return static_cast<bool>(trace_); }
  void emit(int leg, std::string detail, TracePayload payload);

  const World* world_;
  DeliberationPlan plan_;
  ExecutionConfig config_;
  Replanner replanner_;
  Rescheduler rescheduler_;
  GridEnvironment env_;
  Simulation sim_;
  std::function<void(const TraceEvent&)> trace_;

  std::vector<Cell> order_;  // deliveries in tour order
  std::vector<LegRecord> legs_;
  std::vector<double> deadline_;            // cumulative processor deadlines D_i
  std::vector<std::vector<Cell>> planned_;  // per leg, once its slice has ended
  std::vector<bool> deliberated_;
  ProcessorState processor_;
  int next_slice_ = 0;  // next leg the processor will take
  // Tour improvement is in the plan and not over yet (the processor takes
  // it when it reaches leg `prefix`).
  bool improvement_pending_ = false;
  std::size_t decisions_ = 0;
  std::uint64_t tour_exchanges_ = 0;

  RobotMotion robot_;
  int leg_ = 0;  // 1-based current leg; 0 = at l_0
  bool moving_ = false;
  int delivered_ = 0;
  std::vector<bool> visited_;
  std::vector<std::string> violations_;
};

}  // namespace courier
