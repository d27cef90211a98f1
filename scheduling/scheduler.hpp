// make_schedule: every scheduler behind one call, chosen by name (the CLI's
// `scheduler:` key).
//   none | plan-first | greedy    baselines (scheduling/baselines.hpp)
//   pr1                           Sched-1, optimal for a fixed tour
//   pr2                           Sched-2: improve the tour first (needs a tour profile)
//   pr3                           prefix planned, rest improved meanwhile (needs a tour profile)
// Throws std::invalid_argument for an unknown name (listing the known ones),
// a missing tour profile, bad legs or an uncalibrated lambda.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

// The accepted names, in the order above.
const std::vector<std::string_view>& scheduler_names();

Schedule make_schedule(std::string_view scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour);

}  // namespace courier::scheduling
