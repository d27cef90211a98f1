#include "sim/improved_tour.hpp"

#include "planners/two_opt.hpp"

namespace courier {

DistanceMatrix tour_distances(std::span<const Cell> cells, const LegMetric& metric) {
  return DistanceMatrix::from(static_cast<int>(cells.size()), [&](int i, int j) {
    return metric(cells[static_cast<std::size_t>(i)], cells[static_cast<std::size_t>(j)]);
  });
}

ImprovedTour improved_tour(Cell origin, std::span<const Cell> cells, const LegMetric& metric,
                           std::uint64_t budget) {
  std::vector<Cell> all{origin};
  all.insert(all.end(), cells.begin(), cells.end());
  const int n = static_cast<int>(all.size());
  const DistanceMatrix d = tour_distances(all, metric);
  Tour initial(n);
  for (int i = 0; i < n; ++i) initial[i] = i;
  TwoOpt<DistanceMatrix> improver(d, initial, TourKind::open);
  ImprovedTour result;
  result.local_optimum = improver.step(budget) == Outcome::complete;
  result.exchanges = improver.work_done();
  for (int k = 1; k < n; ++k)
    result.order.push_back(all[static_cast<std::size_t>(improver.best()[k])]);
  return result;
}

}  // namespace courier
