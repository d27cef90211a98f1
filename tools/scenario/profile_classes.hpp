// Path profiles conditioned on leg length (Zilberstein and Russell's
// conditional performance profiles): the calibration's legs in classes of d
// (their tertiles), each class with the convex profile of its own legs.
//
// Why: the per-cell profile is not scale-free. On maps a short leg is often
// a straight run and a long one goes round walls; on random worlds the long
// legs of an improved tour are the hard jumps 2-opt could not remove. One
// pooled profile mispredicts each class in opposite directions; Sched-1
// takes a profile per leg and stays exact (scheduling/sched1.hpp). Stored in
// profile files as `profile_classes` and `improved_profile_classes`
// (tools/scenario/profile_yaml.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "scheduling/length_class.hpp"
#include "scheduling/path_profile.hpp"

namespace courier {

struct ProfileClasses {
  std::vector<double> bounds;  // increasing: class c holds bounds[c-1] < d <= bounds[c]
  std::vector<scheduling::PathProfile> profiles;  // bounds.size() + 1 of them

  std::size_t class_of(double d) const { return scheduling::length_class(bounds, d); }
  const scheduling::PathProfile& of(double d) const { return profiles[class_of(d)]; }
};

}  // namespace courier
