// The departure rule (scheduling/departure.hpp): every leg of the schedules
// that plan while the robot drives departs exactly at the later of its
// arrival and the end of its planning, never later (the robot does not idle
// once both are done) and never earlier (check_feasible's B_i >= E_{i-1} and
// planning done by B_i).
#include "scheduling/departure.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/scheduler.hpp"

namespace courier::scheduling {

TEST_CASE("the later of arrival and the end of planning") {
  CHECK(departure(3, 5) == 5);  // planning ends last: the robot waits
  CHECK(departure(5, 3) == 5);  // the robot arrives last: it drives on at once
  CHECK(departure(4, 4) == 4);
}

TEST_CASE("none, greedy and pr1 depart every leg by the rule, on random instances") {
  testing::Draw draw(7);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<double> legs = testing::random_legs(draw, 12);
    const PathProfile profile =
        trial % 2 == 0 ? testing::random_paper_profile(draw) : testing::random_convex_profile(draw);
    for (const std::string name : {"none", "greedy", "pr1"}) {
      const Schedule s = make_schedule(name, profile, legs, std::nullopt);
      INFO("trial " << trial << ", " << name);
      REQUIRE(s.legs.size() == legs.size());
      double arrival = 0;
      for (std::size_t i = 0; i < s.legs.size(); ++i) {
        // The processor's work up to and including leg i's planning.
        double planning_end = 0;
        for (const Slice& slice : s.processor)
          if (slice.kind == SliceKind::path && slice.leg <= i)
            planning_end = std::max(planning_end, slice.end);
        CHECK(s.legs[i].begin == departure(arrival, planning_end));
        arrival = s.legs[i].end;
      }
    }
  }
}

}  // namespace courier::scheduling
