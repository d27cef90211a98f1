#include "scheduling/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace courier::scheduling {
namespace {

// describe("leg ", 3, ": ends at ", 4.5): the pieces, numbers in round-trip precision.
template <typename... Parts>
std::string describe(const Parts&... parts) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << parts);
  return out.str();
}

}  // namespace

std::optional<std::string> check_feasible(const Schedule& s, const PathProfile& profile) {
  return check_feasible(s, profile, profile);
}

std::optional<std::string> check_feasible(const Schedule& s, const PathProfile& rest_profile,
                                          const PathProfile& prefix_profile) {
  std::vector<PathProfile> profiles;
  for (std::size_t i = 0; i < s.legs.size(); ++i)
    profiles.push_back(i < s.prefix ? prefix_profile : rest_profile);
  return check_feasible(s, std::span<const PathProfile>(profiles));
}

std::optional<std::string> check_feasible(const Schedule& s,
                                          std::span<const PathProfile> leg_profiles) {
  if (leg_profiles.size() != s.legs.size())
    return describe(leg_profiles.size(), " profiles for ", s.legs.size(), " legs");
  double scale = 1.0;
  for (const LegPlan& leg : s.legs) scale = std::max({scale, std::abs(leg.end), leg.distance});
  const double tol = 1e-9 * scale;

  double previous_end = 0;
  double first_expected_begin = INFINITY;
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    const LegPlan& leg = s.legs[i];
    const PathProfile& profile = leg_profiles[i];
    if (!(leg.distance >= 0)) return describe("leg ", i, ": negative distance ", leg.distance);
    const double cap = leg.until_complete ? profile.complete_deliberation(leg.distance)
                                          : profile.max_useful_deliberation(leg.distance);
    if (leg.until_complete && !leg.segment_deliberation.empty())
      return describe("leg ", i, ": planned until complete but split over segments");
    if (leg.until_complete && std::abs(leg.deliberation - cap) > tol)
      return describe("leg ", i, ": planned until complete with ", leg.deliberation,
                      " s, the profile's expected cost is ", cap);
    if (!(leg.deliberation >= -tol && leg.deliberation <= cap + tol))
      return describe("leg ", i, ": deliberation ", leg.deliberation, " outside [0, ", cap, "]");
    if (!leg.segment_deliberation.empty()) {
      if (leg.segment_deliberation.size() != profile.segments())
        return describe("leg ", i, ": ", leg.segment_deliberation.size(), " segment parts for ",
                        profile.segments(), " segments");
      double sum = 0;
      for (std::size_t j = 0; j < profile.segments(); ++j) {
        const double part = leg.segment_deliberation[j];
        const double room = leg.distance * profile.width(j);
        if (!(part >= -tol && part <= room + tol))
          return describe("leg ", i, ": segment ", j, " part ", part, " outside [0, ", room, "]");
        sum += part;
      }
      if (std::abs(sum - leg.deliberation) > tol)
        return describe("leg ", i, ": segment parts sum to ", sum, ", not ", leg.deliberation);
    }
    if (!(leg.begin >= previous_end - tol))
      return describe("leg ", i, ": begins at ", leg.begin, ", before the previous leg ends (",
                      previous_end, ")");
    const double want_end =
        leg.begin + (leg.until_complete ? profile.planned_travel(leg.distance)
                                        : profile.travel_time(leg.distance, leg.deliberation));
    if (std::abs(leg.end - want_end) > tol)
      return describe("leg ", i, ": ends at ", leg.end, ", the profile says ", want_end);
    if (leg.expected) first_expected_begin = std::min(first_expected_begin, leg.begin);
    previous_end = leg.end;
  }
  double last_tour_end = 0;  // over all tour slices: the improved tour is known only then
  for (const Slice& slice : s.processor)
    if (slice.kind == SliceKind::tour) last_tour_end = std::max(last_tour_end, slice.end);
  // The end: the robot's, or the processor's when tour improvement it waits
  // for comes last (a Pr-III prefix re-solved with its window).
  if (std::abs(s.predicted_completion - std::max(previous_end, last_tour_end)) > tol)
    return describe("predicted completion ", s.predicted_completion,
                    " is not the end of the last leg (", previous_end, ") or of tour improvement (",
                    last_tour_end, ")");

  std::vector<double> planned(s.legs.size(), 0.0);
  double processor_free = 0;
  double tour = 0;
  for (std::size_t n = 0; n < s.processor.size(); ++n) {
    const Slice& slice = s.processor[n];
    if (!(slice.start >= processor_free - tol && slice.end >= slice.start))
      return describe("slice ", n, ": [", slice.start, ", ", slice.end,
                      "] overlaps the previous slice (ends ", processor_free, ") or is reversed");
    processor_free = slice.end;
    if (slice.kind == SliceKind::tour) {
      tour += slice.end - slice.start;
      if (slice.end > first_expected_begin + tol)
        return describe("slice ", n, ": tour improvement until ", slice.end,
                        ", after the improved tour starts (", first_expected_begin, ")");
      continue;
    }
    if (slice.leg >= s.legs.size())
      return describe("slice ", n, ": leg ", slice.leg, " of ", s.legs.size());
    const LegPlan& leg = s.legs[slice.leg];
    if (slice.end > leg.begin + tol)
      return describe("slice ", n, ": plans leg ", slice.leg, " until ", slice.end,
                      ", after the leg begins (", leg.begin, ")");
    if (leg.expected && slice.start < last_tour_end - tol)
      return describe("slice ", n, ": plans improved-tour leg ", slice.leg, " at ", slice.start,
                      ", before tour improvement ends (", last_tour_end, ")");
    planned[slice.leg] += slice.end - slice.start;
  }
  for (std::size_t i = 0; i < s.legs.size(); ++i)
    if (std::abs(planned[i] - s.legs[i].deliberation) > tol)
      return describe("leg ", i, ": processor slices give ", planned[i],
                      " seconds of planning, the plan says ", s.legs[i].deliberation);
  if (std::abs(tour - s.tour_improvement) > tol)
    return describe("tour slices give ", tour, " seconds, tour_improvement says ",
                    s.tour_improvement);
  return std::nullopt;
}

}  // namespace courier::scheduling
