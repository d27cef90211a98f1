#include "scheduling/policy_replay.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace courier::scheduling {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// One replayed run: the processor's slice under way, the robot's leg, and
// the decisions in between, as sim/execution.cpp takes them.
class Replay {
 public:
  Replay(const ClosedLoopPolicy& policy, std::span<const ReplayedLeg> legs,
         std::span<const double> allotments, const LegSpread& spread, const PathProfile& pooled,
         double expansion_cost, ReplayStart start)
      : policy_(policy),
        legs_(legs),
        spread_(spread),
        pooled_(pooled),
        cost_(expansion_cost),
        prefix_(start.prefix),
        allot_(allotments.begin(), allotments.end()),
        travel_(legs.size(), 0.0),
        now_(start.start) {
    run_.begin.assign(legs.size(), 0.0);
    run_.end.assign(legs.size(), 0.0);
    if (start.decide_first && !legs.empty()) decide(0);
    start_slice();
    try_depart();
  }

  // The events in time order, a slice's end before an arrival at the same instant.
  PolicyRun run() {
    while (delivered_ < legs_.size()) {
      const double slice_end = slicing_ ? slice_end_ : kNever;
      const double arrival = moving_ ? arrival_ : kNever;
      if (slice_end == kNever && arrival == kNever) break;  // nothing left to happen
      now_ = std::min(slice_end, arrival);
      if (slice_end <= arrival)
        on_slice_end();
      else
        on_arrival();
    }
    run_.completion = legs_.empty() ? now_ : run_.end.back();
    return std::move(run_);
  }

 private:
  double searched() const { return now_ - slice_start_ - monitoring_; }
  double need() const { return legs_[open_].need; }

  ClosedLoopPoint point(double overhead) const {
    ClosedLoopPoint p;
    p.now = now_;
    if (moving_) p.robot_busy = std::max(0.0, arrival_ - now_);
    for (std::size_t j = departed_; j < open_; ++j) p.robot_busy += travel_[j];
    for (std::size_t j = open_; j < legs_.size(); ++j) p.open.push_back(legs_[j].distance);
    p.work_done = slicing_ ? searched() : 0;
    p.given_order = open_ < prefix_;
    p.monitoring = overhead;
    return p;
  }

  // A decision at now; true when the slice under way goes on past now
  // (planning on, or paying the monitoring first).
  bool decide(double overhead) {
    if (open_ >= legs_.size()) return false;
    // Only the first open leg's allotment is used before the next decision:
    // each slice starts (start_slice) right after one.
    const ClosedLoopDecision d = policy_.decide(point(overhead), true);
    ++run_.decisions;
    if (d.allotments.empty()) return false;
    allot_[open_] = d.allotments.front();
    if (!slicing_) return false;
    return resize(d.allotments.front(), overhead);
  }

  // The slice under way gets `allotment` in all (never less than it has
  // searched; less than one expansion more is none), plus `overhead`.
  bool resize(double allotment, double overhead) {
    const double done = searched();
    monitoring_ += overhead;
    const bool more = allotment >= done + cost_ * (1 - 1e-9);
    allotted_ = more ? allotment : done;
    slice_end_ = std::max(now_, slice_start_ + monitoring_ + std::min(allotted_, need()));
    stopping_ = !more;
    return slice_end_ > now_;
  }

  void start_slice() {
    if (slicing_ || open_ >= legs_.size()) return;
    slicing_ = true;
    stopping_ = false;
    slice_start_ = now_;
    monitoring_ = 0;
    allotted_ = std::max(0.0, allot_[open_]);
    slice_end_ = now_ + std::min(allotted_, need());
  }

  // A slice its allotment stopped short of a complete path is a monitoring
  // point; the decision may keep planning it.
  void on_slice_end() {
    const bool complete = allotted_ >= need();
    if (!complete && !stopping_ && decide(policy_.rule().monitoring_cost)) return;
    const std::size_t i = open_;
    const double used = std::min(allotted_, need());
    travel_[i] = travel(i, used, allotted_ >= need());
    slicing_ = false;
    ++open_;
    decide(0);
    start_slice();
    try_depart();
  }

  void on_arrival() {
    moving_ = false;
    ++delivered_;
    if (delivered_ < legs_.size()) decide(0);
    start_slice();
    try_depart();
  }

  // The robot at the next leg's start departs once its planning has ended;
  // a leg of length 0 is over at once, with no decision (as in execution).
  void try_depart() {
    while (!moving_ && departed_ < open_ && departed_ < legs_.size()) {
      const std::size_t i = departed_++;
      run_.begin[i] = now_;
      run_.end[i] = run_.begin[i] + travel_[i];
      if (legs_[i].distance > 0) {
        moving_ = true;
        arrival_ = run_.end[i];
      } else {
        ++delivered_;
      }
    }
  }

  // Leg i's travel after `used` seconds of planning (complete: at the last budget).
  double travel(std::size_t i, double used, bool complete) const {
    const double d = legs_[i].distance;
    if (!(d > 0)) return 0;
    const double e = complete ? spread_.budgets.back() : used / cost_ / d;
    return d * pooled_.per_cell_travel(e * cost_) *
           spread_.travel_at(*legs_[i].measured, spread_.at(e));
  }

  const ClosedLoopPolicy& policy_;
  std::span<const ReplayedLeg> legs_;
  const LegSpread& spread_;
  const PathProfile& pooled_;
  double cost_;
  std::size_t prefix_;
  std::vector<double> allot_, travel_;
  PolicyRun run_;
  double now_ = 0;
  // The processor: the first open leg's slice, when one is under way.
  std::size_t open_ = 0;
  bool slicing_ = false, stopping_ = false;
  double slice_start_ = 0, monitoring_ = 0, allotted_ = 0, slice_end_ = 0;
  // The robot: legs departed and delivered, the arrival of the one under way.
  std::size_t departed_ = 0, delivered_ = 0;
  bool moving_ = false;
  double arrival_ = 0;
};

}  // namespace

PolicyRun replay_policy(const ClosedLoopPolicy& policy, std::span<const ReplayedLeg> legs,
                        std::span<const double> allotments, const LegSpread& spread,
                        const PathProfile& pooled, double expansion_cost, ReplayStart start) {
  return Replay(policy, legs, allotments, spread, pooled, expansion_cost, start).run();
}

}  // namespace courier::scheduling
