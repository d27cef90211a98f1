// The distance models used across courier are compiled once here.
#include "planners/held_karp.hpp"

namespace courier {

template ExactTour held_karp(const DistanceMatrix&, TourKind, int);
template ExactTour held_karp(const EuclideanPoints&, TourKind, int);

}  // namespace courier
