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

// One draw's legs: each leg of the given tour a measured leg of its class;
// the expected improved tour's legs measured legs of any length (where the
// spread knows their d), scaled to add up to its length times the residual.
class LegDraws {
 public:
  LegDraws(const sch::Schedule& schedule, const sch::LegSpread& spread, double expansion_cost,
           std::span<const double> residuals)
      : legs_(schedule.legs), spread_(spread), cost_(expansion_cost), residuals_(residuals) {
    for (const sch::LegPlan& leg : legs_)
      if (leg.expected) expected_total_ += leg.distance;
    unequal_ = expected_total_ > 0 && spread.has_distances();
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
      if (!picked) drawn_[i].measured = &spread_.draw(leg.distance, rng.uniform());
      double d =
          picked ? drawn_[i].measured->distance * expected_total_ / drawn_total : leg.distance;
      if (leg.expected) d *= residual;
      drawn_[i].distance = d;
      drawn_[i].need = drawn_[i].measured->complete * cost_ * d;
    }
    return drawn_;
  }

 private:
  const std::vector<sch::LegPlan>& legs_;
  const sch::LegSpread& spread_;
  double cost_;
  std::span<const double> residuals_;
  double expected_total_ = 0;
  bool unequal_ = false;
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
