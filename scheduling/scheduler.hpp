// The schedulers as data: one row per scheduler, with what the rest of the
// program needs to know about it. Every list of schedulers (help text,
// validation, compare, the soak, the stepper) reads this table, and code
// asks a row's traits instead of comparing names. Adding a scheduler means
// one row here and its implementation.
//
//   none | plan-first | greedy    baselines (scheduling/baselines.hpp)
//   pr1                           Sched-1, optimal for a fixed tour
//   pr2                           Sched-2: improve the tour first (needs a tour profile)
//   pr3                           prefix planned, rest improved meanwhile (needs a tour profile)
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

enum class SchedulerId { none, plan_first, greedy, pr1, pr2, pr3 };

// Which calibrated path profile a scheduler plans with by default.
enum class ProfileVariant {
  given_order,    // legs in the order given (the random initial tour)
  improved_order  // legs in 2-opt's improved order (shorter, more detour per cell)
};

using ScheduleFunction = Schedule (*)(const PathProfile& profile, std::span<const double> legs,
                                      const std::optional<TourProfile>& tour);

struct SchedulerTraits {
  SchedulerId id;
  std::string_view name;  // the `scheduler:` key and --scheduler value
  std::string_view help;  // one line
  // Baselines are the schedulers compare pairs everything else against.
  bool baseline = false;
  // Plans every path to completion, whatever the profile's cap.
  bool plans_until_complete = false;
  // A leg's deliberation starts only once the robot stands at its start.
  bool departs_after_arrival = false;
  // The robot stays at l_0 until every path is planned.
  bool plans_everything_first = false;
  // Improves the tour first; needs a tour profile.
  bool needs_tour_profile = false;
  ProfileVariant profile = ProfileVariant::given_order;
  ScheduleFunction make = nullptr;
};

// Every scheduler, in the order above.
std::span<const SchedulerTraits> schedulers();
// The row named `name`, or null.
const SchedulerTraits* find_scheduler(std::string_view name);
const SchedulerTraits& traits(SchedulerId id);
// "none, plan-first, ..." for messages and help.
std::string scheduler_list();

// Throws std::invalid_argument for an unknown name (listing the known ones),
// a missing tour profile, bad legs or an uncalibrated lambda.
Schedule make_schedule(std::string_view scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour);

}  // namespace courier::scheduling
