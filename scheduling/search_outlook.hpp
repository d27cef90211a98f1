// SearchOutlook: a search's dynamic profile, what a monitor needs to decide
// whether the search under way goes on (Hansen and Zilberstein, "Monitoring
// and control of anytime algorithms", AIJ 2001), and search_outlook(), which
// measures it from the calibration's legs (leg_spread.hpp). Used by
// sim/closed_loop.hpp's monitors.
//
// At monitoring points w_0 < w_1 < ... seconds of work, given the search
// is still incomplete at w_j: the expected travel if it stops there, the
// chance it completes before w_{j+1}, and if it does, the expected work it
// then has used and its expected travel. The observable is cheap: whether
// the path is complete.
//
// The horizon is never absorbing: past the last point there is no further
// point to stop at, so the last interval runs to completion (its chance 1,
// the mean work and travel of the searches still incomplete there). A
// monitor that goes on from the last point allots up to `final_work`, by
// which every measured search that reached it was complete.
#pragma once

#include <vector>

#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

struct SearchOutlook {
  std::vector<double> work;              // w_j, increasing (from 0 when the budgets are)
  std::vector<double> stop_travel;       // S_j
  std::vector<double> complete_by_next;  // q_j (the last: 1, it runs to completion)
  std::vector<double> complete_work;     // E[work at completion | in (w_j, w_{j+1}]]
  std::vector<double> complete_travel;   // E[travel | complete in (w_j, w_{j+1}]]
  double final_work = 0;                 // the most work a search from the last point took
};

// The measured legs of d's class as a monitor sees them, for a leg of d
// cells: monitoring points at the spread's budgets (whole expansions for d),
// while at least kMinIncomplete measured legs were still incomplete there;
// from the last, a search runs to completion (too few legs to say more: the
// coarser model, never a forced stop). Travel is each leg's multiplier times
// `pooled`, the profile the spread was measured against. Empty when there
// are no such points.
SearchOutlook search_outlook(const LegSpread& spread, const PathProfile& pooled,
                             double expansion_cost, double d);

}  // namespace courier::scheduling
