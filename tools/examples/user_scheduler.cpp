#include "tools/examples/user_scheduler.hpp"

#include <mutex>
#include <vector>

#include "scheduling/allotment.hpp"
#include "scheduling/scheduler.hpp"

namespace courier::examples {

scheduling::Schedule steepest_schedule(const scheduling::PathProfile& profile,
                                       std::span<const double> legs) {
  const double x1 = profile.segments() > 0 ? profile.breakpoints()[1].x : 0.0;
  std::vector<double> deliberation;
  for (const double d : legs) deliberation.push_back(d * x1);
  return scheduling::allotted_schedule(profile, legs, deliberation);
}

void register_steepest_scheduler() {
  static std::once_flag once;
  std::call_once(once, [] {
    scheduling::SchedulerTraits row;
    row.name = "steepest";
    row.help = "example: each leg gets the profile's steepest segment (d * x_1), no more";
    // Everything else as Sched-1: plans while the robot drives, given order.
    row.make = [](const scheduling::PathProfile& profile, std::span<const double> legs,
                  const std::optional<scheduling::TourProfile>&) {
      return steepest_schedule(profile, legs);
    };
    scheduling::register_scheduler(row);
  });
}

}  // namespace courier::examples
