// The closed loop's statistics over a leg spread (scheduling/leg_spread.hpp,
// search_outlook.hpp, incomplete_profile.hpp, expected_use.hpp), each
// against values worked out by hand from one small spread.
#include "scheduling/leg_spread.hpp"

#include <doctest/doctest.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "scheduling/expected_use.hpp"
#include "scheduling/incomplete_profile.hpp"
#include "scheduling/length_class.hpp"
#include "scheduling/search_outlook.hpp"

namespace courier::scheduling {
namespace {

// One class of 16 measured legs at budgets e = 0, 1, 2, 4 expansions per
// cell, four of each kind:
//   kind  complete  travel multiplier at e = 0, 1, 2, 4
//   A     1         1.2  1.0  1.0  1.0
//   B     1.5       1.4  1.2  1.0  1.0
//   C     3         1.6  1.4  1.2  1.0
//   D     6         2.0  1.8  1.6  1.4
// Still incomplete at e = 0: all 16; at 1: B, C, D (12, kMinIncomplete: A
// completes at 1 exactly); at 2: C, D (8, too few to say).
LegSpread hand_spread() {
  LegSpread s;
  s.budgets = {0, 1, 2, 4};
  s.legs.resize(1);
  const std::vector<LegSpread::Leg> kinds{{1.0, {1.2, 1.0, 1.0, 1.0}, 10},
                                          {1.5, {1.4, 1.2, 1.0, 1.0}, 10},
                                          {3.0, {1.6, 1.4, 1.2, 1.0}, 10},
                                          {6.0, {2.0, 1.8, 1.6, 1.4}, 10}};
  for (const LegSpread::Leg& kind : kinds)
    for (int copy = 0; copy < 4; ++copy) s.legs[0].push_back(kind);
  return s;
}

// The pooled profile the multipliers are relative to: at 0.5 s an
// expansion, y = 2 - e/4 per cell at e expansions per cell (2, 1.75, 1.5, 1
// at the budgets).
constexpr double kCost = 0.5, kD = 10;
PathProfile pooled() { return PathProfile::piecewise({{0, 2}, {4 * kCost, 1}}); }

void check_breakpoints(const PathProfile& p, const std::vector<Breakpoint>& expected) {
  REQUIRE(p.breakpoints().size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK(p.breakpoints()[i].x == doctest::Approx(expected[i].x));
    CHECK(p.breakpoints()[i].y == doctest::Approx(expected[i].y));
  }
}

}  // namespace

TEST_CASE("a spread's classes, draws and travel between budgets") {
  LegSpread s = hand_spread();
  const LegSpread::Leg& d_kind = s.legs[0].back();
  CHECK(s.travel_at(d_kind, 3) == doctest::Approx(1.5));  // half way from 1.6 to 1.4
  CHECK(s.travel_at(d_kind, 1) == doctest::Approx(1.8));
  CHECK(s.travel_at(d_kind, -1) == 2.0);  // before the first budget: the first
  CHECK(s.travel_at(d_kind, 9) == 1.4);   // past the last: the last
  CHECK(s.draw(kD, 0).complete == 1);
  CHECK(s.draw(kD, 0.999).complete == 6);
  CHECK(s.draw(kD, 0.5).complete == 3);  // leg 8 of 16
  // Classes by upper bound: 10 is in the first, 10.5 in the second; past the
  // classes held, the last held.
  s.class_bounds = {10, 20};
  const std::vector<LegSpread::Leg> sample = s.legs[0];
  s.legs.resize(3, sample);
  for (double d : {5.0, 10.0, 10.5, 20.0, 25.0})
    CHECK(s.class_of(d) == length_class(s.class_bounds, d));
  CHECK(s.class_of(10) == 0);
  CHECK(s.class_of(10.5) == 1);
  CHECK(s.class_of(25) == 2);
  s.legs.resize(2);
  CHECK(s.class_of(25) == 1);
  // draw_any: each class a third of the time, u rescaled within it.
  s.legs.resize(3, sample);
  s.legs[2].assign(1, {9, {1, 1, 1, 1}, 30});
  CHECK(s.draw_any(0.9).complete == 9);
  CHECK(s.draw_any(0.34).complete == 1);  // class 1, u = 0.02
}

TEST_CASE("the search outlook of the hand spread, point by point") {
  const SearchOutlook o = search_outlook(hand_spread(), pooled(), kCost, kD);
  // Points at e = 0 and 1 (10 cells: 0 and 10 expansions, 0 and 5 s); at 2
  // only 8 legs are incomplete, so from e = 1 a search runs to completion.
  REQUIRE(o.work.size() == 2);
  CHECK(o.work[0] == 0);
  CHECK(o.work[1] == 5);
  // e = 0, all 16 legs: stopping travels 10 cells x y(0) = 2 x the mean
  // multiplier (1.2 + 1.4 + 1.6 + 2.0) / 4 = 1.55: 31 s. The A legs (4 of
  // 16) complete by e = 1 (at it: the interval includes its end), after
  // 1 x 10 x 0.5 = 5 s of work, and travel 10 x y(4) = 1 x 1.0: 10 s.
  CHECK(o.stop_travel[0] == doctest::Approx(31));
  CHECK(o.complete_by_next[0] == doctest::Approx(0.25));
  CHECK(o.complete_work[0] == doctest::Approx(5));
  CHECK(o.complete_travel[0] == doctest::Approx(10));
  // e = 1, the 12 of B, C, D: stopping, 10 x y(1) = 1.75 x (1.2 + 1.4 +
  // 1.8) / 3: 77/3 s. All complete (the last point), after a mean of
  // (1.5 + 3 + 6) / 3 = 3.5 expansions per cell, 17.5 s, travelling
  // 10 x 1 x (1.0 + 1.0 + 1.4) / 3 = 34/3 s; the most work, D's, 30 s.
  CHECK(o.stop_travel[1] == doctest::Approx(77.0 / 3));
  CHECK(o.complete_by_next[1] == 1);
  CHECK(o.complete_work[1] == doctest::Approx(17.5));
  CHECK(o.complete_travel[1] == doctest::Approx(34.0 / 3));
  CHECK(o.final_work == doctest::Approx(30));
}

TEST_CASE("the outlook's points are whole expansions apart, and need kMinIncomplete legs") {
  // A leg of half a cell: e = 0, 1, 2, 4 are 0, 1 (0.5 rounds up), 1, 2
  // expansions; e = 2 repeats e = 1 and is dropped. At the point e = 2 (one
  // expansion) only C and D are incomplete, too few: one point, e = 0, run
  // to completion (all 16 legs, the most work 6 x 0.5 x 0.5 = 1.5 s).
  const SearchOutlook half = search_outlook(hand_spread(), pooled(), kCost, 0.5);
  REQUIRE(half.work.size() == 1);
  CHECK(half.complete_by_next[0] == 1);
  CHECK(half.complete_work[0] == doctest::Approx((1 + 1.5 + 3 + 6) / 4 * 0.5 * 0.5));
  CHECK(half.final_work == doctest::Approx(1.5));
  // Eleven legs: nothing to say.
  LegSpread few = hand_spread();
  few.legs[0].resize(kMinIncomplete - 1);
  CHECK(search_outlook(few, pooled(), kCost, kD).work.empty());
  CHECK(search_outlook(LegSpread{}, pooled(), kCost, kD).work.empty());
}

TEST_CASE("the incomplete-leg profile of the hand spread, after 0, 2.5 and 5 s of work") {
  const LegSpread s = hand_spread();
  // After 5 s (e0 = 1): B, C, D (A needed 1, not more). y(e) x their mean
  // multiplier at e = 1, 2, 4:
  // 1.75 x 4.4/3, 1.5 x 3.8/3 = 1.9, 1 x 3.4/3, at 0, 0.5, 1.5 s a cell from
  // now; convex (slopes 4/3, 23/30).
  const std::optional<PathProfile> at5 = incomplete_profile(s, pooled(), kCost, kD, 5);
  REQUIRE(at5);
  check_breakpoints(*at5, {{0, 7.7 / 3}, {0.5, 1.9}, {1.5, 3.4 / 3}});
  // From the start (e0 = 0), all 16: 2 x 6.2/4, 1.75 x 5.4/4, 1.5 x 4.8/4,
  // 1 x 4.4/4 at 0, 0.5, 1, 2.
  const std::optional<PathProfile> at0 = incomplete_profile(s, pooled(), kCost, kD, 0);
  REQUIRE(at0);
  check_breakpoints(*at0, {{0, 3.1}, {0.5, 2.3625}, {1, 1.8}, {2, 1.1}});
  // After 2.5 s (e0 = 0.5, between budgets): all 16, at e = 0.5 travelling
  // y(0.5) = 1.875 x (1.1 + 1.3 + 1.5 + 1.9) / 4, then as from the start at
  // the budgets 1, 2, 4, 0.25, 0.75, 1.75 s a cell from now.
  const std::optional<PathProfile> mid = incomplete_profile(s, pooled(), kCost, kD, 2.5);
  REQUIRE(mid);
  check_breakpoints(*mid, {{0, 1.875 * 5.8 / 4}, {0.25, 2.3625}, {0.75, 1.8}, {1.75, 1.1}});
  // After 10 s (e0 = 2) only C and D are left: too few.
  CHECK(!incomplete_profile(s, pooled(), kCost, kD, 10));
  // A mean above the chord is hulled away: with C travelling 1.8 at e = 2,
  // 1.5 x 4.4/3 = 2.2 lies above the chord from 7.7/3 to 3.4/3 (2.09 there).
  LegSpread dent = s;
  for (LegSpread::Leg& leg : dent.legs[0])
    if (leg.complete == 3) leg.travel[2] = 1.8;
  const std::optional<PathProfile> hulled = incomplete_profile(dent, pooled(), kCost, kD, 5);
  REQUIRE(hulled);
  check_breakpoints(*hulled, {{0, 7.7 / 3}, {1.5, 3.4 / 3}});
}

TEST_CASE("the twins agree: the outlook's stop travel is the incomplete profile's at once") {
  const LegSpread s = hand_spread();
  const SearchOutlook o = search_outlook(s, pooled(), kCost, kD);
  for (std::size_t j = 0; j < o.work.size(); ++j) {
    const std::optional<PathProfile> p = incomplete_profile(s, pooled(), kCost, kD, o.work[j]);
    REQUIRE(p);
    CHECK(kD * p->per_cell_travel(0) == doctest::Approx(o.stop_travel[j]));
  }
}

TEST_CASE("expected use of the hand spread, and the allotment for a use") {
  const LegSpread s = hand_spread();
  // The legs need 0.5, 0.75, 1.5, 3 s a cell (four each): planned until
  // complete or x, they use E[min(x, need)]: 0.5 at 0.5, 0.8125 at 1,
  // 1.1875 at 2, and 1.4375 planned until complete.
  const PathProfile p = PathProfile::piecewise({{0, 3}, {0.5, 2}, {1, 1.5}, {2, 1.25}});
  const PathProfile q = expected_use_profile(s, p, kCost, kD);
  check_breakpoints(q, {{0, 3}, {0.5, 2}, {0.8125, 1.5}, {1.1875, 1.25}});
  CHECK(q.complete_at() == doctest::Approx(1.4375));
  // The inverse, seconds for the leg of 10 cells: a use of 8.125 s (0.8125
  // a cell) needs an allotment of 10 s; up to the least need the two are
  // equal; 1.3125 a cell (13.125 s) needs 2.5 a cell; every leg complete at
  // 3 (a use of 14.375 s or more).
  CHECK(allotment_for_use(s, kCost, kD, 5) == doctest::Approx(5));
  CHECK(allotment_for_use(s, kCost, kD, 8.125) == doctest::Approx(10));
  CHECK(allotment_for_use(s, kCost, kD, 11.875) == doctest::Approx(20));
  CHECK(allotment_for_use(s, kCost, kD, 1) == doctest::Approx(1));
  CHECK(allotment_for_use(s, kCost, kD, 13.125) == doctest::Approx(25));
  CHECK(allotment_for_use(s, kCost, kD, 14.375) == doctest::Approx(30));
  CHECK(allotment_for_use(s, kCost, kD, 50) == doctest::Approx(30));
  // The needs in the sample's order, and the sorted form gives the same.
  const std::vector<double> needs = complete_costs(s, kCost, kD);
  REQUIRE(needs.size() == 16);
  CHECK(needs.front() == 0.5);
  CHECK(needs.back() == 3);
  CHECK(allotment_for_use(needs, kD, 11.875) == allotment_for_use(s, kCost, kD, 11.875));
  // Without a spread: unchanged.
  CHECK(expected_use_profile(LegSpread{}, p, kCost, kD).breakpoints().size() == 4);
  CHECK(allotment_for_use(LegSpread{}, kCost, kD, 7) == 7);
  CHECK(complete_costs(LegSpread{}, kCost, kD).empty());
}

}  // namespace courier::scheduling
