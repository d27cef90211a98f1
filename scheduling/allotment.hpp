// A schedule from per-leg deliberation allotments: what a scheduler written
// outside the sources returns from its decisions (register_scheduler in
// scheduling/scheduler.hpp; a Python scheduler in tools/python). The
// timeline is built the way every built-in scheduler builds it: the
// processor plans the legs in order, as early as possible; leg i begins when
// the robot has arrived and its path is planned; each allotment is clamped to
// [0, what the profile can use on that leg].
#pragma once

#include <span>

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling {

// Throws SchedulingError (bad_argument) for bad legs, a count of allotments
// other than the count of legs, or an allotment that is not a finite number
// >= 0. The schedule's id is its row's once make_schedule returns it (none
// until then).
Schedule allotted_schedule(const PathProfile& profile, std::span<const double> legs,
                           std::span<const double> deliberation);

}  // namespace courier::scheduling
