#include "scheduling/closed_loop_model.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

#include "scheduling/expected_use.hpp"
#include "scheduling/incomplete_profile.hpp"
#include "scheduling/length_class.hpp"

namespace courier::scheduling {

namespace {

// A leg length in the spread's class k (its classes are by upper bound).
double distance_in_class(const LegSpread& spread, std::size_t k) {
  const std::vector<double>& bounds = spread.class_bounds;
  return k < bounds.size() ? bounds[k] : bounds.empty() ? 1.0 : 2 * bounds.back();
}

}  // namespace

ClosedLoopModel::ClosedLoopModel(Inputs inputs) : in_(std::move(inputs)) {
  if (in_.spread && in_.spread->empty()) in_.spread.reset();
  if (!in_.spread || !in_.expected_use) return;
  // Made once: every decision asks for every open leg. One expected-use
  // profile per pair of classes (the profile's of d, the spread's of d), and
  // each spread class's complete costs, sorted.
  const LegSpread& spread = *in_.spread;
  const std::size_t own_classes = std::max<std::size_t>(in_.class_profiles.size(), 1);
  for (std::size_t c = 0; c < own_classes; ++c) {
    table_.emplace_back();
    const PathProfile& own = in_.class_profiles.empty() ? in_.profile : in_.class_profiles[c];
    for (std::size_t k = 0; k < spread.legs.size(); ++k)
      table_.back().push_back(
          expected_use_profile(spread, own, in_.expansion_cost, distance_in_class(spread, k)));
  }
  for (std::size_t k = 0; k < spread.legs.size(); ++k) {
    sorted_needs_.push_back(
        complete_costs(spread, in_.expansion_cost, distance_in_class(spread, k)));
    std::sort(sorted_needs_.back().begin(), sorted_needs_.back().end());
  }
}

const PathProfile& ClosedLoopModel::class_profile(double d) const {
  if (in_.class_profiles.empty()) return in_.profile;
  return in_.class_profiles[length_class(in_.class_bounds, d)];
}

const PathProfile& ClosedLoopModel::open_profile(double d) const {
  if (table_.empty()) return class_profile(d);
  const std::size_t own = in_.class_profiles.empty() ? 0 : length_class(in_.class_bounds, d);
  return table_[own][in_.spread->class_of(d)];
}

double ClosedLoopModel::allotment_for_use(double d, double use) const {
  if (sorted_needs_.empty()) return use;
  return scheduling::allotment_for_use(sorted_needs_[in_.spread->class_of(d)], d, use);
}

PathProfile ClosedLoopModel::incomplete(double d, double work) const {
  if (in_.spread)
    if (const std::optional<PathProfile>& p = measured_incomplete(d, work)) return *p;
  return class_profile(d).after(work / d);
}

const std::optional<PathProfile>& ClosedLoopModel::measured_incomplete(double d,
                                                                       double work) const {
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  auto [at, added] = memo_->incomplete.try_emplace({d, work});
  if (!added) return at->second;
  const LegSpread& spread = *in_.spread;
  const double cost = in_.expansion_cost;
  if (!(d > 0) || !(cost > 0)) return at->second;  // incomplete_profile's answer: none
  // The legs still incomplete are the same for every work that leaves as many.
  const std::size_t c = spread.class_of(d);
  const double e0 = work / cost / d;
  auto [legs, new_legs] = memo_->incomplete_legs.try_emplace({c, incomplete_count(spread, c, e0)});
  if (new_legs) legs->second = incomplete_legs(spread, c, e0);
  at->second = incomplete_profile(spread, in_.profile, cost, d, work, legs->second);
  return at->second;
}

const SearchOutlook* ClosedLoopModel::outlook(double d) const {
  if (!in_.spread) return nullptr;
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  auto [at, added] = memo_->outlooks.try_emplace(d);
  if (added) {
    SearchOutlook o = search_outlook(*in_.spread, in_.profile, in_.expansion_cost, d);
    if (!o.work.empty()) at->second = std::make_unique<const SearchOutlook>(std::move(o));
  }
  return at->second.get();
}

double ClosedLoopModel::travel(int planned_cells, int unplanned_distance) const {
  return planned_cells / in_.speed + in_.profile.unplanned_travel(unplanned_distance);
}

RunState ClosedLoopModel::state(double now, double robot_busy, std::vector<double> open,
                                double work_done, double window) const {
  RunState state;
  state.now = now;
  state.robot_busy = robot_busy;
  state.open = std::move(open);
  state.window = window;
  if (has_open_profiles()) {
    state.open_profiles.reserve(state.open.size());
    for (const double d : state.open) state.open_profiles.push_back(&open_profile(d));
  }
  if (state.open.empty() || !(work_done > 0)) return state;
  // A slice never outruns its leg's useful planning; clamp the rounding.
  const PathProfile& first = has_open_profiles() ? *state.open_profiles.front() : in_.profile;
  state.work_done = std::min(work_done, first.max_useful_deliberation(state.open.front()));
  // What the measured legs still incomplete after that work say (without
  // them, sched1_from shifts the first leg's own profile).
  if (in_.spread && state.open.front() > 0)
    state.first_profile = incomplete(state.open.front(), work_done);
  return state;
}

std::string ClosedLoopModel::describe() const {
  std::ostringstream out;
  auto profile_line = [&out](const PathProfile& p) {
    for (const Breakpoint& b : p.breakpoints()) out << " (" << b.x << ", " << b.y << ")";
    out << "\n";
  };
  out << "closed-loop model: " << in_.speed << " cells/s, " << in_.expansion_cost
      << " s per expansion\n";
  out << "  profile (s/cell of planning, s/cell of travel):";
  profile_line(in_.profile);
  for (std::size_t c = 0; c < in_.class_profiles.size(); ++c) {
    out << "  class " << c << " (d ";
    if (c < in_.class_bounds.size())
      out << "<= " << in_.class_bounds[c];
    else
      out << "> " << (in_.class_bounds.empty() ? 0.0 : in_.class_bounds.back());
    out << "):";
    profile_line(in_.class_profiles[c]);
  }
  if (!in_.spread) {
    out << "  measured legs: none (a search under way follows its profile shifted by its work)\n";
  } else {
    out << "  measured legs:";
    for (const std::vector<LegSpread::Leg>& sample : in_.spread->legs) out << " " << sample.size();
    out << " per class of d, at " << in_.spread->budgets.size() << " budgets\n";
  }
  out << "  open legs priced by "
      << (prices_by_use()       ? "the planning they are expected to use"
          : has_open_profiles() ? "their class's allotment"
                                : "their allotment")
      << "\n";
  return out.str();
}

}  // namespace courier::scheduling
