// The distance models used across courier are compiled once here.
#include "planners/or_opt.hpp"

namespace courier {

template class OrOpt<DistanceMatrix>;
template class OrOpt<EuclideanPoints>;

}  // namespace courier
