#include "sim/execution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>

#include "sim/improved_tour.hpp"

namespace courier {
namespace {

// Whole units of work that fit in `seconds` at `cost` each. The epsilon keeps
// 5.0 / 0.01 = 499.999... from losing a unit to rounding.
std::uint64_t units(double seconds, double cost) {
  if (std::isinf(seconds)) return std::numeric_limits<std::uint64_t>::max();
  if (!(seconds > 0)) return 0;
  return static_cast<std::uint64_t>(std::floor(seconds / cost * (1 + 1e-12) + 1e-9));
}

// Seconds for people (`detail`): four significant digits, "5.7 s". The
// exact figures are the entry's typed fields.
std::string fmt_seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g s", t);
  return buffer;
}

std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")";
}

}  // namespace

Execution::Execution(const World& world, DeliberationPlan plan, ExecutionConfig config,
                     Replanner replanner, Rescheduler rescheduler)
    : world_(&world),
      plan_(std::move(plan)),
      config_(config),
      replanner_(std::move(replanner)),
      rescheduler_(std::move(rescheduler)),
      env_(world.grid),
      order_(world.deliveries),
      robot_(world.grid, world.start, config.speed, config.motion, config.navigator) {
  if (!(config_.speed > 0) || !(config_.expansion_cost > 0) || !(config_.exchange_cost > 0))
    throw std::invalid_argument("speed and planning costs must be positive");
  if (plan_.legs.size() != order_.size() || plan_.prefix > order_.size())
    throw std::invalid_argument("the plan has " + std::to_string(plan_.legs.size()) +
                                " legs for a tour of " + std::to_string(order_.size()));
  if (!config_.planner) config_.planner = astar_planner();
  env_.attach_landmarks(config_.landmarks);
  visited_.assign(order_.size(), false);
  legs_.assign(order_.size(), {});
  deadline_.assign(order_.size(), 0);
  planned_.assign(order_.size(), {});
  deliberated_.assign(order_.size(), false);
  improvement_pending_ = plan_.tour_improvement > 0 && order_.size() - plan_.prefix > 1;
  set_legs(0, plan_.legs, 0);
  start_slice(0);
  try_depart();
}

// The kernel loop: one event, and the clock checked.
bool Execution::step() {
  const double before = sim_.now();
  if (!sim_.step()) return false;
  if (sim_.now() < before) violation("time went backwards");
  return true;
}

void Execution::run() {
  while (step()) {
  }
  if (!done())
    violation("the run ended with " + std::to_string(order_.size() - delivered_) +
              " deliveries left");
}

void Execution::set_legs(std::size_t first, const std::vector<LegAllotment>& allotments,
                         double t0) {
  double cumulative = t0;
  Cell from = first == 0 ? world_->start : order_[first - 1];
  for (std::size_t i = first; i < order_.size(); ++i) {
    const LegAllotment& a = allotments[i - first];
    LegRecord& leg = legs_[i];
    leg.from = from;
    leg.to = order_[i];
    leg.distance = config_.metric(from, order_[i]);
    leg.scheduled_allotment = a.deliberation;
    leg.predicted_begin = t0 + a.predicted_begin;
    leg.predicted_end = t0 + a.predicted_end;
    cumulative += a.deliberation;
    deadline_[i] = cumulative;
    from = order_[i];
  }
}

void Execution::start_tour_improvement() {
  processor_ = ProcessorImproving{.start = sim_.now(), .end = {}};
  std::uint64_t budget = units(plan_.tour_improvement, config_.exchange_cost);
  // Closed loop after a prefix: improve until the robot really stands at
  // l_prefix, plus the wait the plan chose there (to convergence, or cut on
  // its arrival: end_improvement_on_arrival).
  if (rescheduler_ && plan_.prefix > 0)
    budget = units(legs_[plan_.prefix - 1].finished ? planned_wait() : kUntilComplete,
                   config_.exchange_cost);
  improve(budget);
}

double Execution::planned_wait() const {
  return std::max(0.0, plan_.predicted_improvement_end - legs_[plan_.prefix - 1].predicted_end);
}

// 2-opt for `budget` exchanges (fewer at a local optimum) over an open tour
// from l_prefix through the deliveries after it, on the config's tour metric
// (Manhattan unless a landmark table is given: the robot need not return,
// and plans on distances it knows); its end is scheduled.
void Execution::improve(std::uint64_t budget) {
  ProcessorImproving& improving = std::get<ProcessorImproving>(processor_);
  const std::size_t first = plan_.prefix;
  const Cell origin = first == 0 ? world_->start : order_[first - 1];
  const auto rest = std::span<const Cell>(order_).subspan(first);
  ImprovedTour tour = improved_tour(origin, rest, config_.tour_metric, budget);
  tour_exchanges_ = tour.exchanges;
  std::vector<Cell> improved(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(first));
  improved.insert(improved.end(), tour.order.begin(), tour.order.end());
  const double end = improving.start + static_cast<double>(tour_exchanges_) * config_.exchange_cost;
  improving.end =
      sim_.schedule_at(std::max(end, sim_.now()), static_cast<int>(EventKind::slice_end),
                       [this, improved](Simulation&) { finish_tour_improvement(improved); });
}

// Closed loop after a prefix: once the robot stands at l_prefix, tour
// improvement ends after the wait the plan chose there (now, if none).
void Execution::end_improvement_on_arrival() {
  const auto* improving = std::get_if<ProcessorImproving>(&processor_);
  if (improving == nullptr || !rescheduler_ || plan_.prefix == 0 ||
      static_cast<std::size_t>(leg_) != plan_.prefix)
    return;
  const std::uint64_t budget =
      units(sim_.now() + planned_wait() - improving->start, config_.exchange_cost);
  if (budget >= tour_exchanges_) return;
  sim_.cancel(improving->end);
  improve(budget);
}

void Execution::finish_tour_improvement(std::vector<Cell> improved) {
  const double start = std::get<ProcessorImproving>(processor_).start;
  processor_ = ProcessorIdle{};
  improvement_pending_ = false;
  order_ = std::move(improved);
  const std::size_t first = plan_.prefix;
  std::vector<double> distances;
  Cell from = first == 0 ? world_->start : order_[first - 1];
  for (std::size_t i = first; i < order_.size(); ++i) {
    distances.push_back(config_.metric(from, order_[i]));
    from = order_[i];
  }
  std::vector<LegAllotment> rest(plan_.legs.begin() + static_cast<std::ptrdiff_t>(first),
                                 plan_.legs.end());
  if (replanner_) {
    DeliberationPlan replanned = replanner_(distances);
    if (replanned.legs.size() != distances.size())
      throw std::invalid_argument("the re-planner returned a plan of the wrong length");
    rest = std::move(replanned.legs);
    std::copy(rest.begin(), rest.end(), plan_.legs.begin() + static_cast<std::ptrdiff_t>(first));
  }
  set_legs(first, rest, sim_.now());
  const std::optional<double> predicted = reschedule();
  if (tracing()) {
    const TourSliceEnd tour{.start = start,
                            .used = sim_.now() - start,
                            .exchanges = tour_exchanges_,
                            .predicted_completion = predicted};
    emit(0,  // tour improvement belongs to no leg
         "tour improvement: " + std::to_string(tour_exchanges_) + " exchanges in " +
             fmt_seconds(tour.used),
         tour);
  }
  start_slice(static_cast<int>(first));
  try_depart();
}

void Execution::start_slice(int i) {
  if (i >= static_cast<int>(order_.size()) || !processor_idle() || i != next_slice_) return;
  if (improvement_pending_ && static_cast<std::size_t>(i) == plan_.prefix) {
    start_tour_improvement();
    return;
  }
  const LegAllotment& allot = plan_.legs[i];
  // The greedy baseline plans a leg only once the robot stands at its start.
  if (allot.after_arrival && (moving_ || leg_ != i)) return;
  LegRecord& leg = legs_[i];
  const double start = sim_.now();
  // Its own allotment, exactly (an earlier until-complete leg or a start
  // after D_{i-1}, as for after-arrival legs, must not cut it); with
  // carry-over also what earlier slices left, up to D_i (infinite after an
  // until-complete leg).
  leg.allotted = config_.carry_over && !rescheduler_
                     ? std::max(allot.deliberation, deadline_[i] - start)
                     : allot.deliberation;
  // The search runs its whole allotment now (the slice's end is then known);
  // a closed-loop decision mid-slice resizes it (resize_slice).
  std::unique_ptr<PathSearch> search = config_.planner(env_, leg.from, leg.to);
  search->step(units(leg.allotted, config_.expansion_cost));
  if (search->outcome() == Outcome::exhausted || search->outcome() == Outcome::invalid)
    violation("leg " + std::to_string(i + 1) + ": A* found no path, though the world promises one");
  leg.expansions = search->work_done();
  leg.path_complete = search->outcome() == Outcome::complete;
  leg.deliberation_start = start;
  leg.deliberation_end = start + static_cast<double>(leg.expansions) * config_.expansion_cost;
  processor_ =
      ProcessorSlicing{.leg = i, .search = std::move(search), .end = {}, .stopping = false};
  slicing()->end = schedule_slice_end(i);
}

EventId Execution::schedule_slice_end(int i) {
  return sim_.schedule_at(legs_[i].deliberation_end, static_cast<int>(EventKind::slice_end),
                          [this, i](Simulation&) { on_slice_end(i); });
}

// Closed loop: a search its allotment stopped short of a complete path is a
// decision point; the decision may keep planning this leg.
void Execution::on_slice_end(int i) {
  if (!slicing()->search->done() && !slicing()->stopping) {
    const std::uint64_t before = slicing()->search->work_done();
    reschedule(config_.monitoring_cost);
    if (sim_.pending(slicing()->end)) {
      // Planning on, or stopping once the monitoring is paid.
      slicing()->stopping = slicing()->search->work_done() == before;
      return;
    }
  }
  planned_[i] = slicing()->search->best_path();
  processor_ = ProcessorIdle{};
  end_slice(i);
}

void Execution::resize_slice(double allotment, double overhead) {
  ProcessorSlicing& slice = *slicing();
  LegRecord& leg = legs_[slice.leg];
  const double searched = sim_.now() - leg.deliberation_start - leg.monitoring;
  leg.monitoring += overhead;
  // Never fewer expansions than have begun by now: the one under way finishes.
  const double begun = std::ceil(searched / config_.expansion_cost - 1e-9);
  const std::uint64_t target =
      std::max(units(allotment, config_.expansion_cost), static_cast<std::uint64_t>(begun));
  const std::uint64_t done = slice.search->work_done();
  // The processor gave it the expansion under way as well.
  leg.allotted = std::max(allotment, static_cast<double>(target) * config_.expansion_cost);
  if (overhead == 0 && (target == done || (target > done && slice.search->done()))) {
    leg.allotted = std::max(allotment, static_cast<double>(done) * config_.expansion_cost);
    return;  // ends as it would have
  }
  if (target > done && !slice.search->done()) {
    slice.search->step(target - done);
  } else if (target < done) {  // the search ran further than it now may: redo it to `target`
    slice.search = config_.planner(env_, leg.from, leg.to);
    slice.search->step(target);
  }
  leg.expansions = slice.search->work_done();
  leg.path_complete = slice.search->outcome() == Outcome::complete;
  // (Not before now: `begun` may round a hair below it.)
  leg.deliberation_end =
      std::max(sim_.now(), leg.deliberation_start + leg.monitoring +
                               static_cast<double>(leg.expansions) * config_.expansion_cost);
  sim_.cancel(slice.end);
  slice.end = schedule_slice_end(slice.leg);
}

// The decision point, built here alone: the clock, the travel ahead of the
// robot, the open legs and, before a Pr-III improvement, the plan's window.
DecisionPoint Execution::decision_point() const {
  DecisionPoint point;
  point.now = sim_.now();
  point.robot = robot_.position();
  point.leg = leg_;
  const auto k = static_cast<int>(order_.size());
  const int first_open = this->first_open();
  point.first_open = static_cast<std::size_t>(first_open);
  if (const ProcessorSlicing* slice = slicing())
    point.work_done =
        sim_.now() - legs_[slice->leg].deliberation_start - legs_[slice->leg].monitoring;
  // The leg the robot is on, from where it stands; then the planned legs after it.
  if (leg_ >= 1 && legs_[leg_ - 1].started && !legs_[leg_ - 1].finished)
    point.ahead.push_back(robot_.travel_left(config_.metric));
  for (int i = leg_; i < first_open && i < k; ++i) {
    const std::vector<Cell>& path = planned_[i];
    DecisionPoint::Travel travel;
    if (!path.empty() && path.front() == legs_[i].from) {
      travel.planned_cells = static_cast<int>(path.size() - 1);
      travel.unplanned_distance = config_.metric(path.back(), legs_[i].to);
    } else {
      travel.unplanned_distance = legs_[i].distance;
    }
    point.ahead.push_back(travel);
  }
  const auto prefix = static_cast<int>(plan_.prefix);
  point.given_order = first_open < prefix;
  // Before tour improvement only the prefix is decided; the rest is the plan's.
  const int open_end = improvement_pending_ ? prefix : k;
  for (int i = first_open; i < open_end; ++i) point.open_distances.push_back(legs_[i].distance);
  if (improvement_pending_) {
    point.window = plan_.tour_improvement;
    point.rest = plan_.predicted_completion -
                 std::max(plan_.predicted_improvement_end, legs_[prefix - 1].predicted_end);
  }
  return point;
}

std::optional<double> Execution::reschedule(double overhead) {
  if (!rescheduler_ || done()) return std::nullopt;
  // While tour improvement is pending only a prefix still being planned is
  // decided (Pr-II improves first: nothing then).
  if (improvement_pending_ &&
      (plan_.prefix == 0 || static_cast<std::size_t>(first_open()) >= plan_.prefix))
    return std::nullopt;
  DecisionPoint point = decision_point();
  point.monitoring = overhead;
  const Decision decision = rescheduler_(point);
  if (decision.allotments.size() != point.open_distances.size())
    throw std::invalid_argument("the rescheduler decided " +
                                std::to_string(decision.allotments.size()) + " allotments for " +
                                std::to_string(point.open_distances.size()) + " open legs");
  for (std::size_t n = 0; n < decision.allotments.size(); ++n) {
    const std::size_t i = point.first_open + n;
    plan_.legs[i].deliberation = decision.allotments[n];
    legs_[i].scheduled_allotment = decision.allotments[n];
  }
  if (slicing() != nullptr && !decision.allotments.empty())
    resize_slice(decision.allotments.front(), overhead);
  ++decisions_;
  return decision.predicted_completion;
}

void Execution::end_slice(int i) {
  deliberated_[i] = true;
  next_slice_ = i + 1;
  const std::optional<double> predicted = reschedule();
  if (tracing()) {
    // Both allotments: what the schedule gave and what the processor could give.
    const LegRecord& leg = legs_[i];
    const PathSliceEnd slice{.start = leg.deliberation_start,
                             .used = leg.realised_deliberation(),
                             .scheduled = leg.scheduled_allotment,
                             .allotted = leg.allotted,
                             .expansions = leg.expansions,
                             .path_complete = leg.path_complete,
                             .predicted_completion = predicted};
    emit(i + 1,
         "leg " + std::to_string(i + 1) + " planned: " + std::to_string(slice.expansions) +
             " expansions in " + fmt_seconds(slice.used) + " of " +
             (std::isinf(slice.scheduled) ? std::string("a plan until complete")
                                          : fmt_seconds(slice.scheduled) + " scheduled") +
             (slice.path_complete ? ", complete" : ", partial"),
         slice);
  }
  start_slice(next_slice_);
  try_depart();
}

void Execution::try_depart() {
  if (moving_ || done() || leg_ >= static_cast<int>(order_.size()) || !deliberated_[leg_]) return;
  if (plan_.plan_all_first && next_slice_ < static_cast<int>(order_.size())) return;
  moving_ = true;  // committed: the depart event is pending
  sim_.schedule_at(sim_.now(), static_cast<int>(EventKind::depart),
                   [this](Simulation&) { depart(); });
}

void Execution::depart() {
  LegRecord& leg = legs_[leg_];
  ++leg_;
  leg.begin = sim_.now();
  leg.started = true;
  if (leg.deliberation_end > leg.begin)
    violation("leg " + std::to_string(leg_) + " started before its deliberation ended");
  robot_.begin_leg(planned_[leg_ - 1], leg.to);
  if (tracing()) {
    const int cells = static_cast<int>(robot_.path().size() - 1);
    emit(leg_,
         "leg " + std::to_string(leg_) + " to " + cell_text(leg.to) + ", " + std::to_string(cells) +
             " planned cells",
         Departure{.path_cells = cells,
                   .to = leg.to,
                   .distance = leg.distance,
                   .predicted_begin = leg.predicted_begin,
                   .predicted_end = leg.predicted_end,
                   .path = robot_.path()});
  }
  move();
}

// Moves the robot into its next cell (scheduled one cell's time ahead), or
// finishes the leg when it stands on the goal.
void Execution::move() {
  if (robot_.position() == legs_[leg_ - 1].to) {  // a leg of length 0
    arrive();
    start_slice(next_slice_);
    try_depart();
    return;
  }
  const std::optional<RobotMotion::Step> step = robot_.next_step();
  if (!step) {
    violation("leg " + std::to_string(leg_) + ": the fallback navigator is stuck at " +
              cell_text(robot_.position()));
    moving_ = false;
    return;
  }
  sim_.schedule_in(step->seconds, static_cast<int>(EventKind::move),
                   [this, to = step->to, along = step->along_plan](Simulation&) {
                     on_move({.to = to, .seconds = 0, .along_plan = along});
                   });
}

// The robot enters `step.to`: one cell of its leg, perhaps the last.
void Execution::on_move(RobotMotion::Step step) {
  if (manhattan(robot_.position(), step.to) != 1)
    violation("the robot jumped from " + cell_text(robot_.position()) + " to " +
              cell_text(step.to));
  if (world_->grid.blocked(step.to))
    violation("the robot entered the blocked cell " + cell_text(step.to));
  robot_.move_to(step.to);
  LegRecord& current = legs_[leg_ - 1];
  (step.along_plan ? current.planned_cells : current.fallback_cells) += 1;
  const bool arrival = robot_.position() == current.to;
  std::optional<double> predicted;
  if (arrival) {
    arrive();
    end_improvement_on_arrival();
    predicted = reschedule();
    if (predicted) current.completion_predicted_at_end = *predicted;
  }
  if (tracing()) {
    Move traced{.along_plan = step.along_plan, .predicted_completion = predicted, .arrival = {}};
    if (arrival)
      traced.arrival = Arrival{.detail = "leg " + std::to_string(leg_) + " delivered: " +
                                         std::to_string(current.planned_cells) + " planned and " +
                                         std::to_string(current.fallback_cells) + " fallback cells",
                               .begin = current.begin,
                               .planned_cells = current.planned_cells,
                               .fallback_cells = current.fallback_cells,
                               .predicted_end = current.predicted_end};
    emit(leg_, step.along_plan ? "planned" : "fallback", std::move(traced));
  }
  if (!arrival) {
    move();
    return;
  }
  start_slice(next_slice_);
  try_depart();
}

// The robot stands on its leg's delivery: the leg is over.
void Execution::arrive() {
  LegRecord& leg = legs_[leg_ - 1];
  leg.end = sim_.now();
  leg.finished = true;
  moving_ = false;
  const auto k = static_cast<std::size_t>(leg_ - 1);
  if (visited_[k]) violation("delivery " + std::to_string(leg_) + " visited twice");
  visited_[k] = true;
  ++delivered_;
  robot_.end_leg();
}

void Execution::violation(std::string what) {
  violations_.push_back("t=" + std::to_string(sim_.now()) + ": " + std::move(what));
}

void Execution::emit(int leg, std::string detail, TracePayload payload) {
  trace_(TraceEvent{.number = sim_.executed(),
                    .time = sim_.now(),
                    .leg = leg,
                    .cell = robot_.position(),
                    .detail = std::move(detail),
                    .payload = std::move(payload)});
}

}  // namespace courier
