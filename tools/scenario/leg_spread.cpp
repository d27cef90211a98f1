#include "tools/scenario/leg_spread.hpp"

#include <algorithm>

namespace courier {

std::size_t LegSpread::class_of(double d) const {
  std::size_t c = 0;
  while (c < class_bounds.size() && d > class_bounds[c]) ++c;
  return std::min(c, legs.size() - 1);
}

const LegSpread::Leg& LegSpread::draw(double d, double u) const {
  const std::vector<Leg>& sample = legs[class_of(d)];
  const auto i = static_cast<std::size_t>(u * static_cast<double>(sample.size()));
  return sample[std::min(i, sample.size() - 1)];
}

double LegSpread::travel_at(const Leg& leg, double e) const {
  if (budgets.size() == 1 || e <= budgets.front()) return leg.travel.front();
  if (e >= budgets.back()) return leg.travel.back();
  std::size_t j = 0;
  while (budgets[j + 1] < e) ++j;
  const double f = (e - budgets[j]) / (budgets[j + 1] - budgets[j]);
  return (1 - f) * leg.travel[j] + f * leg.travel[j + 1];
}

}  // namespace courier
