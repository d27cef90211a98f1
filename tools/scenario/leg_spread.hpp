// The spread of single legs around the pooled path profile, as calibration
// measured it: what a prediction interval resamples.
//
// The profile predicts a leg's expected travel; a real leg deviates (A*'s
// expansions per cell are heavy-tailed, so a path may be complete long
// before its allotment ends or far from complete when it ends; the fallback
// may wall-follow). For each class of leg length d (upper bounds chosen from
// the data: tertiles), `legs` keeps a sample of measured legs, each with the
// expansions per cell its complete plan took and, at each calibration budget
// e (expansions per cell), its travel over the pooled expected travel for its
// d. Resampling whole legs keeps the two together. Each leg also keeps its d,
// so that the legs of a tour not yet known (pr2's and pr3's expected improved
// tour) can be drawn with the unequal lengths real tours have. Stored in
// profile files as `spread` (tools/scenario/profile_yaml.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "sim/search_outlook.hpp"

namespace courier {

struct LegSpread {
  struct Leg {
    double complete = 0;         // expansions per cell of its complete plan
    std::vector<double> travel;  // per budget: travel / (d * pooled travel per cell)
    double distance = 0;         // its d, cells (0: a file from before distances were kept)
  };
  std::vector<double> class_bounds;    // increasing upper bounds of d; the last class is open
  std::vector<double> budgets;         // expansions per cell, increasing
  std::vector<std::vector<Leg>> legs;  // [class] sampled legs

  bool empty() const { return budgets.empty() || legs.empty(); }
  // Every sampled leg knows its d.
  bool has_distances() const;
  // A measured leg of any class, for a uniform draw u in [0, 1): the classes
  // are tertiles of d, so each is drawn a third of the time.
  const Leg& draw_any(double u) const;
  std::size_t class_of(double d) const;
  // A measured leg of d's class, for a uniform draw u in [0, 1).
  const Leg& draw(double d, double u) const { return draw_in(class_of(d), u); }
  // A measured leg of class c, the same way.
  const Leg& draw_in(std::size_t c, double u) const {
    const std::vector<Leg>& sample = legs[c];
    const auto i = static_cast<std::size_t>(u * static_cast<double>(sample.size()));
    return sample[std::min(i, sample.size() - 1)];
  }
  // A leg's travel multiplier at e expansions per cell, between budgets.
  double travel_at(const Leg& leg, double e) const;
  // Where e falls among the budgets, looked up once for many legs:
  // travel_at(leg, at(e)) == travel_at(leg, e).
  struct Budget {
    std::size_t j = 0;  // between budgets j and j + 1 (or the first / last)
    double f = 0;       // the fraction of the way from j to j + 1
    enum { first, between, last } where = first;
  };
  Budget at(double e) const;
  double travel_at(const Leg& leg, const Budget& b) const;
};

// What more planning buys a leg of d cells whose search is still incomplete
// after `work` seconds (a dynamic profile, in the sense of Hansen and
// Zilberstein, conditioned on the work done and on the search not being
// complete yet): over the measured legs of d's class that needed more than
// that, their mean travel at each budget beyond it (each leg's multiplier
// times `pooled`, the profile the spread was measured against), as a convex
// profile from now (the lower hull). Nothing when fewer than kMinIncomplete
// such legs were measured: too few to say.
inline constexpr std::size_t kMinIncomplete = 12;

// The same legs as a monitor sees them (sim/search_outlook.hpp), for a leg
// of d cells: monitoring points at the spread's budgets (whole expansions),
// while at least kMinIncomplete measured legs of d's class were still
// incomplete there; from the last, a search runs to completion (too few legs
// to say more: the coarser model, never a forced stop). Empty when there are
// none.
SearchOutlook search_outlook(const LegSpread& spread, const scheduling::PathProfile& pooled,
                             double expansion_cost, double d);
std::optional<scheduling::PathProfile> incomplete_profile(const LegSpread& spread,
                                                          const scheduling::PathProfile& pooled,
                                                          double expansion_cost, double d,
                                                          double work);

// A leg's profile in the planning it is expected to use. Planned "until the
// path is complete or the allotment x ends", a leg of d's class uses
// E[min(x, its complete plan's cost)] per cell, over the measured legs; a
// closed loop gets the rest of x back at once, so that, not x, is what the
// planning costs it. The profile's travel at x, put at that expected use
// (the lower hull, strictly falling): Sched-1 on it sets aside what the legs
// will use, and the closed loop extends a leg still incomplete at the end of
// its share. `profile` unchanged when the spread has no legs for d.
scheduling::PathProfile expected_use_profile(const LegSpread& spread,
                                             const scheduling::PathProfile& profile,
                                             double expansion_cost, double d);
// The allotment (seconds) under which a leg of d cells is expected to use
// `use` seconds of planning, the inverse of expected_use_profile's mapping;
// `use` itself when the spread has no legs for d.
double allotment_for_use(const LegSpread& spread, double expansion_cost, double d, double use);
// The same from the class's complete_costs, sorted (made once by a caller
// that asks at every decision).
double allotment_for_use(std::span<const double> sorted_needs, double d, double use);
// What each measured leg of d's class needed to complete, seconds per cell,
// in the sample's order; empty without a spread.
std::vector<double> complete_costs(const LegSpread& spread, double expansion_cost, double d);

}  // namespace courier
