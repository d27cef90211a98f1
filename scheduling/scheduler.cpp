#include "scheduling/scheduler.hpp"

#include <stdexcept>
#include <string>

#include "scheduling/baselines.hpp"
#include "scheduling/pr3.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"

namespace courier::scheduling {

const std::vector<std::string_view>& scheduler_names() {
  static const std::vector<std::string_view> names{"none", "plan-first", "greedy",
                                                   "pr1",  "pr2",        "pr3"};
  return names;
}

Schedule make_schedule(std::string_view scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour) {
  if (scheduler == "none") return schedule_none(profile, legs);
  if (scheduler == "plan-first") return schedule_plan_first(profile, legs);
  if (scheduler == "greedy") return schedule_greedy(profile, legs);
  if (scheduler == "pr1") return sched1(profile, legs);
  if (scheduler == "pr2" || scheduler == "pr3") {
    if (!tour)
      throw std::invalid_argument("scheduler " + std::string(scheduler) +
                                  " needs a tour profile (tour_profile)");
    return scheduler == "pr2" ? sched2(profile, legs, *tour) : pr3(profile, legs, *tour);
  }
  std::string known;
  for (std::string_view name : scheduler_names())
    known += (known.empty() ? "" : ", ") + std::string(name);
  throw std::invalid_argument("unknown scheduler '" + std::string(scheduler) +
                              "' (known: " + known + ")");
}

}  // namespace courier::scheduling
