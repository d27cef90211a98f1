#include "scheduling/allotment.hpp"

#include <cmath>
#include <stdexcept>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {

Schedule allotted_schedule(const PathProfile& profile, std::span<const double> legs,
                           std::span<const double> deliberation) {
  detail::validate_legs(legs);
  if (deliberation.size() != legs.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "the scheduler gave " + std::to_string(deliberation.size()) +
                              " allotments for " + std::to_string(legs.size()) + " legs");
  for (std::size_t i = 0; i < deliberation.size(); ++i)
    if (!(std::isfinite(deliberation[i]) && deliberation[i] >= 0))
      throw SchedulingError(SchedulingError::Code::bad_argument,
                            "the scheduler's allotment for leg " + std::to_string(i + 1) +
                                " is not a finite number >= 0");
  detail::TimelineBuilder builder(profile, SchedulerId::none, legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) builder.add_leg(legs[i], deliberation[i]);
  return builder.finish();
}

}  // namespace courier::scheduling
