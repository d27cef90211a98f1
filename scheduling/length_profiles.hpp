// LengthProfiles: a path profile for each class of leg length d
// (length_class.hpp), for schedulers that plan legs they do not know yet.
//
// Why: Sched-2 and Pr-III plan the expected improved tour, k equal legs of
// a length that depends on how long the tour is improved, so the profile of
// those legs is not known before the trade-off is solved. A closed loop
// prices a leg by the planning legs of its class are expected to use
// (expected_use.hpp), which differs from class to class; with one class
// (no bounds) this is a single profile, and the schedulers do exactly what
// they do with a PathProfile.
#pragma once

#include <cstddef>
#include <vector>

#include "scheduling/length_class.hpp"
#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

struct LengthProfiles {
  std::vector<double> bounds;         // increasing upper bounds of d; may be empty
  std::vector<PathProfile> profiles;  // bounds.size() + 1, one per class

  std::size_t classes() const { return profiles.size(); }
  std::size_t class_of(double d) const { return length_class(bounds, d); }
  const PathProfile& of(double d) const { return profiles[class_of(d)]; }
  // d in class c: bounds[c - 1] < d <= bounds[c] (0 and unbounded at the ends).
  double lower(std::size_t c) const { return c == 0 ? 0.0 : bounds[c - 1]; }
  bool bounded_above(std::size_t c) const { return c < bounds.size(); }
};

}  // namespace courier::scheduling
