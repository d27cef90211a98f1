#include "scheduling/detail/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scheduling/departure.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling::detail {

std::vector<double> split_by_segment(const PathProfile& profile, double distance, double delta) {
  std::vector<double> parts(profile.segments(), 0.0);
  for (std::size_t j = 0; j < parts.size() && delta > 0; ++j) {
    parts[j] = std::min(delta, distance * profile.width(j));
    delta -= parts[j];
  }
  return parts;
}

void validate_legs(std::span<const double> legs) {
  if (legs.empty())
    throw SchedulingError(SchedulingError::Code::bad_argument, "legs: need at least one leg");
  for (std::size_t i = 0; i < legs.size(); ++i)
    if (!(std::isfinite(legs[i]) && legs[i] >= 0))
      throw SchedulingError(SchedulingError::Code::bad_argument,
                            "legs[" + std::to_string(i) + "]: must be a finite distance >= 0");
}

void TimelineBuilder::add_tour_improvement(double seconds) {
  if (seconds <= 0) return;
  schedule_.processor.push_back({SliceKind::tour, 0, clock_.processor, clock_.processor + seconds});
  clock_.processor += seconds;
  schedule_.tour_improvement += seconds;
}

void TimelineBuilder::add_leg(double distance, double deliberation, bool expected) {
  deliberation = std::clamp(deliberation, 0.0, profile_->max_useful_deliberation(distance));
  LegPlan leg;
  leg.distance = distance;
  leg.deliberation = deliberation;
  leg.segment_deliberation = split_by_segment(*profile_, distance, deliberation);
  leg.expected = expected;
  place(std::move(leg), profile_->travel_time(distance, deliberation));
}

void TimelineBuilder::add_complete_leg(double distance) {
  LegPlan leg;
  leg.distance = distance;
  leg.deliberation = profile_->complete_deliberation(distance);
  leg.until_complete = true;
  place(std::move(leg), profile_->planned_travel(distance));
}

void TimelineBuilder::place(LegPlan leg, double travel) {
  if (leg.deliberation > 0)
    schedule_.processor.push_back({SliceKind::path, schedule_.legs.size(), clock_.processor,
                                   clock_.processor + leg.deliberation});
  // A tour-improvement slice blocks the robot too: the next location is not
  // known until it ends, so expected legs wait for the processor.
  leg.begin = clock_.place(leg.deliberation, travel);
  leg.end = clock_.robot;
  schedule_.legs.push_back(std::move(leg));
}

Schedule TimelineBuilder::finish(std::size_t prefix) {
  schedule_.predicted_completion = clock_.robot;
  schedule_.prefix = prefix;
  return std::move(schedule_);
}

}  // namespace courier::scheduling::detail
