// SearchOutlook: a search's dynamic profile, what a monitor needs to decide
// whether the search under way goes on (Hansen and Zilberstein, "Monitoring
// and control of anytime algorithms", AIJ 2001). Measured by calibration
// (tools/scenario/leg_spread.hpp), used by sim/closed_loop.hpp's monitors.
//
// At monitoring points w_0 = 0 < w_1 < ... seconds of work, given the search
// is still incomplete at w_j: the expected travel if it stops there, the
// chance it completes before w_{j+1}, and if it does, the expected work it
// then has used and its expected travel. The observable is cheap: whether
// the path is complete.
#pragma once

#include <vector>

namespace courier {

struct SearchOutlook {
  std::vector<double> work;              // w_j, increasing from 0
  std::vector<double> stop_travel;       // S_j
  std::vector<double> complete_by_next;  // q_j (the last: 0, monitoring ends there)
  std::vector<double> complete_work;     // E[work at completion | in (w_j, w_{j+1}]]
  std::vector<double> complete_travel;   // E[travel | complete in (w_j, w_{j+1}]]
};

}  // namespace courier
