// The distance models used across courier are compiled once here.
#include "planners/two_opt.hpp"

namespace courier {

template class TwoOpt<DistanceMatrix>;
template class TwoOpt<EuclideanPoints>;

}  // namespace courier
