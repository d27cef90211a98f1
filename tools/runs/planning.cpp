#include "tools/runs/planning.hpp"

#include <cmath>
#include <stdexcept>

#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "tools/scenario/default_profile.hpp"

namespace courier {

scheduling::PathProfile scenario_profile(const Scenario& s) {
  if (s.profile) return *s.profile;
  if (s.abstract())
    throw InputError(s.file, 0, 0,
                     "an abstract scenario needs a 'profile' (paper or breakpoints form)");
  // pr2 and pr3 drive the improved tour's legs: its profile (default_profile.hpp).
  return default_path_profile(s.expansion_cost, s.speed,
                              s.scheduler == "pr2" || s.scheduler == "pr3");
}

std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour) {
  std::vector<double> legs;
  Cell from = start;
  for (Cell to : tour) {
    legs.push_back(manhattan(from, to));
    from = to;
  }
  return legs;
}

std::optional<scheduling::TourProfile> scenario_tour_profile(const Scenario& s, std::size_t legs,
                                                             const Grid* grid) {
  if (s.tour_profile || (s.scheduler != "pr2" && s.scheduler != "pr3")) return s.tour_profile;
  if (grid == nullptr)
    throw InputError(s.file, 0, 0,
                     "scheduler " + s.scheduler +
                         " needs a 'tour_profile' {optimal_length, lambda, exchange_time}");
  // Grid scenarios: the calibrated model for the world's size.
  const int locations = static_cast<int>(legs) + 1;
  if (!default_tour_calibrated(locations))
    throw InputError(s.file, 0, 0,
                     "no calibrated tour model for " + std::to_string(locations) +
                         " locations (the built-in profile covers " + default_tour_coverage() +
                         "); give a tour_profile",
                     InputError::Kind::uncalibrated);
  return default_tour_profile(locations, grid->width(), grid->height(), s.exchange_cost);
}

scheduling::Schedule plan_legs(const Scenario& s, const std::vector<double>& legs,
                               const Grid* grid) {
  const scheduling::PathProfile profile = scenario_profile(s);
  const std::optional<scheduling::TourProfile> tour = scenario_tour_profile(s, legs.size(), grid);
  try {
    return scheduling::make_schedule(s.scheduler, profile, legs, tour);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, 0, e.what());
  }
}

scheduling::Schedule plan_scenario(const Scenario& s) {
  if (s.abstract()) return plan_legs(s, s.legs, nullptr);
  const World w = build_world(s);
  return plan_legs(s, leg_distances(w.start, w.deliveries), &w.grid);
}

DeliberationPlan deliberation_plan(const scheduling::Schedule& schedule) {
  DeliberationPlan plan;
  plan.scheduler = schedule.scheduler;
  plan.tour_improvement = schedule.tour_improvement;
  plan.predicted_completion = schedule.predicted_completion;
  plan.prefix = schedule.prefix;
  plan.plan_all_first = schedule.scheduler == "plan-first";
  const bool full = schedule.scheduler == "plan-first" || schedule.scheduler == "greedy";
  for (const auto& leg : schedule.legs) {
    LegAllotment a;
    // The baselines plan every path to completion, whatever the profile's cap.
    a.deliberation = full ? kUntilComplete : leg.deliberation;
    a.predicted_begin = leg.begin;
    a.predicted_end = leg.end;
    a.after_arrival = schedule.scheduler == "greedy";
    plan.legs.push_back(a);
  }
  return plan;
}

Replanner replanner_for(const Scenario& s) {
  const scheduling::PathProfile profile = scenario_profile(s);
  return [profile](const std::vector<double>& legs) {
    scheduling::Schedule schedule = scheduling::sched1(profile, legs);
    return deliberation_plan(schedule);
  };
}

Json schedule_json(const scheduling::Schedule& s) {
  Json legs = Json::array();
  for (const auto& leg : s.legs) {
    Json j{{"distance", leg.distance},
           {"deliberation", leg.deliberation},
           {"begin", leg.begin},
           {"end", leg.end}};
    if (leg.expected) j["expected"] = true;
    if (leg.until_complete) j["until_complete"] = true;  // deliberation is the expected cost
    legs.push_back(j);
  }
  Json processor = Json::array();
  for (const auto& slice : s.processor) {
    Json j{{"kind", slice.kind == scheduling::SliceKind::path ? "path" : "tour"}};
    if (slice.kind == scheduling::SliceKind::path) j["leg"] = slice.leg + 1;
    j["start"] = slice.start;
    j["end"] = slice.end;
    processor.push_back(j);
  }
  return {{"scheduler", s.scheduler},
          {"predicted_completion", s.predicted_completion},
          {"tour_improvement", {{"time", s.tour_improvement}}},
          {"prefix", s.prefix},
          {"legs", legs},
          {"processor", processor}};
}

}  // namespace courier
