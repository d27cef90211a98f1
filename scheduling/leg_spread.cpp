#include "scheduling/leg_spread.hpp"

#include "scheduling/length_class.hpp"

namespace courier::scheduling {

std::size_t LegSpread::class_of(double d) const {
  return std::min(length_class(class_bounds, d), legs.size() - 1);
}

bool LegSpread::has_distances() const {
  if (legs.empty()) return false;
  for (const std::vector<Leg>& sample : legs)
    for (const Leg& leg : sample)
      if (!(leg.distance > 0)) return false;
  return true;
}

const LegSpread::Leg& LegSpread::draw_any(double u) const {
  const double at = u * static_cast<double>(legs.size());
  const std::size_t c = std::min(static_cast<std::size_t>(at), legs.size() - 1);
  return draw_in(c, at - static_cast<double>(c));
}

LegSpread::Budget LegSpread::at(double e) const {
  if (budgets.size() == 1 || e <= budgets.front()) return {};
  if (e >= budgets.back()) return {0, 0, Budget::last};
  // The first j with e <= budgets[j + 1].
  const auto j = static_cast<std::size_t>(std::lower_bound(budgets.begin() + 1, budgets.end(), e) -
                                          (budgets.begin() + 1));
  return {j, (e - budgets[j]) / (budgets[j + 1] - budgets[j]), Budget::between};
}

double LegSpread::travel_at(const Leg& leg, const Budget& b) const {
  switch (b.where) {
    case Budget::first:
      return leg.travel.front();
    case Budget::last:
      return leg.travel.back();
    case Budget::between:
      break;
  }
  return (1 - b.f) * leg.travel[b.j] + b.f * leg.travel[b.j + 1];
}

double LegSpread::travel_at(const Leg& leg, double e) const { return travel_at(leg, at(e)); }

}  // namespace courier::scheduling
