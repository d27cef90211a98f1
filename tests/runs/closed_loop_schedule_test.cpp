// The up-front schedules of pr2-cl and pr3-cl (tools/runs/planning.hpp's
// plan_scenario) set aside the planning their legs are expected to use, as
// the closed loop prices them, not Sched-2's allotment: on standard worlds
// no leg of the expected improved tour is given more than a plan to
// completion of its class of d uses on average (the measured legs'
// needs), though the open-loop twin's allotment gives more; and pr2 and
// pr3 keep their allotments.
#include <doctest/doctest.h>

#include <numeric>
#include <string>
#include <vector>

#include "scheduling/expected_use.hpp"
#include "scheduling/scheduler.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/resolved_scenario.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

using namespace courier;

std::string standard(const std::string& scheduler, int seed, double cost) {
  return "name: standard\nseed: " + std::to_string(seed) +
         "\nworld: {width: 64, height: 64, obstacle_density: 0.2}\ndeliveries: 12\n"
         "planning: {expansion_cost: " +
         std::to_string(cost) + "}\nscheduler: " + scheduler + "\n";
}

ResolvedScenario resolve(const std::string& scheduler, int seed, double cost) {
  return ResolvedScenario(parse_scenario(standard(scheduler, seed, cost), "standard.yaml"));
}

double set_aside(const scheduling::Schedule& s) {
  double total = 0;
  for (const scheduling::LegPlan& leg : s.legs) total += leg.deliberation;
  return total;
}

// What a leg of d cells uses on average planned to completion: d times the
// mean need per cell of the measured legs of its class.
double complete_use(const ResolvedScenario& r, double d) {
  const LegSpread* spread = r.model(scheduling::ProfileVariant::given_order).spread;
  const std::vector<double> needs =
      scheduling::complete_costs(*spread, r.scenario().expansion_cost, d);
  return d * std::accumulate(needs.begin(), needs.end(), 0.0) / static_cast<double>(needs.size());
}

}  // namespace

TEST_CASE("pr2-cl and pr3-cl set aside no more than their legs use, pr2 and pr3 their allotment") {
  int improved = 0, beyond = 0;
  for (const double cost : {0.15, 0.3, 0.9})
    for (int seed = 1; seed <= 4; ++seed)
      for (const auto& [closed, open] : {std::pair{"pr2-cl", "pr2"}, std::pair{"pr3-cl", "pr3"}}) {
        INFO(closed << " seed " << seed << " cost " << cost);
        const ResolvedScenario cl = resolve(closed, seed, cost);
        const ResolvedScenario ol = resolve(open, seed, cost);
        REQUIRE(cl.model(scheduling::ProfileVariant::given_order).spread != nullptr);
        const scheduling::Schedule by_use = plan_scenario(cl);
        const scheduling::Schedule allotted = plan_scenario(ol);
        // The open loop's schedule is its row's make, untouched.
        const scheduling::Schedule own =
            scheduling::make_schedule(ol.traits(), ol.model().profile, ol.legs(), ol.tour(),
                                      &ol.model(scheduling::ProfileVariant::given_order).profile);
        CHECK(set_aside(allotted) == set_aside(own));
        CHECK(allotted.tour_improvement == own.tour_improvement);
        for (const scheduling::LegPlan& leg : by_use.legs)
          CHECK(leg.deliberation <= complete_use(cl, leg.distance) * (1 + 1e-9));
        for (const scheduling::LegPlan& leg : allotted.legs)
          if (leg.deliberation > complete_use(ol, leg.distance) * 1.01) ++beyond;
        if (by_use.tour_improvement > 0) ++improved;
        CHECK(set_aside(by_use) < set_aside(allotted));
      }
  CHECK(improved > 0);  // the expected improved tour's legs are among those checked
  CHECK(beyond > 0);    // and the allotment would fail the check
}
