#include "tools/runs/closed_loop_forecast.hpp"

#include <algorithm>
#include <vector>

#include "scheduling/policy_replay.hpp"
#include "sim/rng.hpp"
#include "tools/scenario/quantile.hpp"

namespace courier {

namespace sch = courier::scheduling;

namespace {

// Where the replay starts: after Pr-II's tour improvement (the schedule's
// last tour slice), with a decision there; else at 0 on the plan's allotments.
std::optional<sch::ReplayStart> replay_start(const sch::Schedule& schedule) {
  const bool improves = schedule.tour_improvement > 0 && schedule.legs.size() - schedule.prefix > 1;
  sch::ReplayStart start{.start = 0, .decide_first = false, .prefix = schedule.prefix};
  if (!improves) return start;
  if (schedule.prefix > 0) return std::nullopt;  // a Pr-III prefix first: not replayed
  for (const sch::Slice& slice : schedule.processor)
    if (slice.kind == sch::SliceKind::tour) start.start = std::max(start.start, slice.end);
  start.decide_first = true;
  return start;
}

// The measured legs nearest in d to each given leg: within a class of d the
// travel per cell of a complete path falls with d (on standard worlds from
// 1.10 at d <= 17 to 1.07 at 25 < d <= 32) and the planning per cell rises,
// so a leg drawn from its whole class travels and plans like the class's
// mean leg, and the long legs of a class, which weigh most in the
// completion, are predicted too slow. kNearestLegs, a third of a class of
// the built-in calibration's 150.
constexpr std::size_t kNearestLegs = 50;

class NearestLegs {
 public:
  explicit NearestLegs(const sch::LegSpread& spread) {
    for (const std::vector<sch::LegSpread::Leg>& sample : spread.legs)
      for (const sch::LegSpread::Leg& leg : sample) by_d_.push_back(&leg);
    std::stable_sort(by_d_.begin(), by_d_.end(),
                     [](const auto* a, const auto* b) { return a->distance < b->distance; });
  }
  // The first of the kNearestLegs measured legs nearest d (fewer: all).
  std::size_t window(double d) const {
    const std::size_t m = std::min(kNearestLegs, by_d_.size());
    std::size_t lo = static_cast<std::size_t>(
        std::lower_bound(by_d_.begin(), by_d_.end(), d,
                         [](const auto* leg, double x) { return leg->distance < x; }) -
        by_d_.begin());
    std::size_t hi = lo;
    while (hi - lo < m) {
      if (hi == by_d_.size() || (lo > 0 && d - by_d_[lo - 1]->distance <= by_d_[hi]->distance - d))
        --lo;
      else
        ++hi;
    }
    return lo;
  }
  bool empty() const { return by_d_.empty(); }
  // A measured leg of the window starting at `first`, for a uniform draw u in [0, 1).
  const sch::LegSpread::Leg& draw(std::size_t first, double u) const {
    const std::size_t m = std::min(kNearestLegs, by_d_.size());
    const auto i = std::min(static_cast<std::size_t>(u * static_cast<double>(m)), m - 1);
    return *by_d_[first + i];
  }

 private:
  std::vector<const sch::LegSpread::Leg*> by_d_;
};

// One draw's legs: each leg of the given tour one of the measured legs
// nearest its d (a measured leg of its class where the spread does not know
// their d); the expected improved tour's legs measured legs of any length,
// scaled to add up to its length times the residual.
class LegDraws {
 public:
  LegDraws(const sch::Schedule& schedule, const sch::LegSpread& spread, double expansion_cost,
           std::span<const double> residuals)
      : legs_(schedule.legs),
        spread_(spread),
        nearest_(spread),
        cost_(expansion_cost),
        residuals_(residuals) {
    for (const sch::LegPlan& leg : legs_)
      if (leg.expected) expected_total_ += leg.distance;
    known_d_ = spread.has_distances() && !nearest_.empty();
    unequal_ = expected_total_ > 0 && known_d_;
    for (const sch::LegPlan& leg : legs_)
      window_.push_back(known_d_ ? nearest_.window(leg.distance) : 0);
    drawn_.resize(legs_.size());
  }

  const std::vector<sch::ReplayedLeg>& draw(Rng& rng) {
    const double u = expected_total_ > 0 ? rng.uniform() : 0.0;
    const double residual =
        expected_total_ > 0 && residuals_.size() >= 2 ? at_quantile(residuals_, u) : 1.0;
    double drawn_total = 0;
    for (std::size_t i = 0; unequal_ && i < legs_.size(); ++i)
      if (legs_[i].expected) {
        drawn_[i].measured = &spread_.draw_any(rng.uniform());
        drawn_total += drawn_[i].measured->distance;
      }
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      const sch::LegPlan& leg = legs_[i];
      const bool picked = unequal_ && leg.expected;
      if (!picked) drawn_[i].measured = own(i, rng.uniform());
      double d =
          picked ? drawn_[i].measured->distance * expected_total_ / drawn_total : leg.distance;
      if (leg.expected) d *= residual;
      drawn_[i].distance = d;
      drawn_[i].need = drawn_[i].measured->complete * cost_ * d;
    }
    return drawn_;
  }

 private:
  // Leg i of the given tour (or an expected leg of unknown d), for a uniform u.
  const sch::LegSpread::Leg* own(std::size_t i, double u) const {
    if (known_d_ && !legs_[i].expected) return &nearest_.draw(window_[i], u);
    return &spread_.draw(legs_[i].distance, u);
  }

  const std::vector<sch::LegPlan>& legs_;
  const sch::LegSpread& spread_;
  NearestLegs nearest_;
  double cost_;
  std::span<const double> residuals_;
  double expected_total_ = 0;
  bool known_d_ = false, unequal_ = false;
  std::vector<std::size_t> window_;
  std::vector<sch::ReplayedLeg> drawn_;
};

// The quantile of n sorted draws at which a new draw is below with chance
// p: the (p (n + 1))-th order statistic, between neighbours (at_quantile's
// position q (n - 1) counts from 0), held within the draws.
double covering(double p, int n) {
  if (n < 2) return p;
  const double q = (p * (n + 1) - 1) / (n - 1);
  return std::clamp(q, 0.0, 1.0);
}

}  // namespace

std::optional<ClosedLoopForecast> closed_loop_forecast(
    const sch::ClosedLoopPolicy& policy, const sch::Schedule& schedule,
    const sch::LegSpread& spread, const sch::PathProfile& pooled, double expansion_cost,
    std::span<const double> tour_residuals, int draws) {
  if (spread.empty() || schedule.legs.empty() || draws < 1) return std::nullopt;
  const std::optional<sch::ReplayStart> start = replay_start(schedule);
  if (!start) return std::nullopt;
  const std::size_t k = schedule.legs.size();
  std::vector<double> allotments;
  for (const sch::LegPlan& leg : schedule.legs) allotments.push_back(leg.deliberation);
  LegDraws legs(schedule, spread, expansion_cost, tour_residuals);
  Rng rng(0x5c4f0e3a9b81d267ULL);
  ClosedLoopForecast forecast;
  forecast.begin.assign(k, 0.0);
  forecast.end.assign(k, 0.0);
  std::vector<double> completion;
  completion.reserve(static_cast<std::size_t>(draws));
  for (int n = 0; n < draws; ++n) {
    const sch::PolicyRun run = sch::replay_policy(policy, legs.draw(rng), allotments, spread,
                                                  pooled, expansion_cost, *start);
    for (std::size_t i = 0; i < k; ++i) {
      forecast.begin[i] += run.begin[i] / draws;
      forecast.end[i] += run.end[i] / draws;
    }
    forecast.completion += run.completion / draws;
    completion.push_back(run.completion);
  }
  std::sort(completion.begin(), completion.end());
  forecast.interval = rounded_outward(at_quantile(completion, covering(0.05, draws)),
                                      at_quantile(completion, covering(0.95, draws)));
  return forecast;
}

}  // namespace courier
