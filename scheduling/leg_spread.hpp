// LegSpread: the spread of single legs around the pooled path profile, as
// calibration measured it: what a prediction interval resamples and what the
// closed loop's statistics (search_outlook.hpp, incomplete_profile.hpp,
// expected_use.hpp) are computed from.
//
// The profile predicts a leg's expected travel; a real leg deviates (A*'s
// expansions per cell are heavy-tailed, so a path may be complete long
// before its allotment ends or far from complete when it ends; the fallback
// may wall-follow). For each class of leg length d (length_class.hpp; upper
// bounds chosen from the data: tertiles), `legs` keeps a sample of measured
// legs, each with the expansions per cell its complete plan took and, at each
// calibration budget e (expansions per cell), its travel over the pooled
// expected travel for its d. Resampling whole legs keeps the two together.
// Each leg also keeps its d, so that the legs of a tour not yet known (pr2's
// and pr3's expected improved tour) can be drawn with the unequal lengths
// real tours have. The tools store it in profile files as `spread`.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "scheduling/lower_hull.hpp"

namespace courier::scheduling {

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
  // d's class (length_class), the last class held for a d beyond them.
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

// The fewest measured legs still incomplete at some work that the closed
// loop's statistics speak for: with fewer, too few to say (the coarser model
// is used instead).
inline constexpr std::size_t kMinIncomplete = 12;

// The profiles made from the sample's means (incomplete_profile.hpp,
// expected_use.hpp) keep a hull vertex only 1e-12 relative below the one
// before: a mean over many legs rounds.
inline constexpr FallTolerance kSpreadFall{.relative = 1e-12};

}  // namespace courier::scheduling
