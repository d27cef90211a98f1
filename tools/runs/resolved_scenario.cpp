#include "tools/runs/resolved_scenario.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "sim/input_error.hpp"
#include "tools/io/file_cache.hpp"
#include "tools/runs/planning.hpp"
#include "tools/scenario/scenario_metric.hpp"

namespace courier {
namespace {

using scheduling::ProfileVariant;

LegOrderModel model_of(const Scenario& s, ProfileVariant variant) {
  return {scenario_profile(s, variant), scenario_profile_classes(s, variant),
          scenario_spread(s, variant)};
}

std::size_t index_of(ProfileVariant variant) {
  return variant == ProfileVariant::improved_order ? 1 : 0;
}

}  // namespace

ResolvedScenario::ResolvedScenario(Scenario s, std::optional<World> world)
    : scenario_(std::move(s)), traits_(scheduling::find_scheduler(scenario_.scheduler)) {
  const Scenario& sc = scenario_;
  if (traits_ == nullptr)
    throw InputError(
        sc.file, 0, 0,
        "unknown scheduler '" + sc.scheduler + "' (known: " + scheduling::scheduler_list() + ")");
  if (!sc.abstract()) {
    world_ = world ? std::move(world) : build_world(sc);
    metric_ = scenario_leg_metric(sc, world_->grid);
    legs_ = leg_distances(world_->start, world_->deliveries, metric_);
  } else {
    legs_ = sc.legs;
  }
  try {
    // The default profiles scale with speed and costs: extreme ones overflow.
    models_[index_of(traits_->profile)] = model_of(sc, traits_->profile);
    const auto given = ProfileVariant::given_order;
    if (!models_[index_of(given)]) models_[index_of(given)] = model_of(sc, given);
    tour_ = scenario_tour_profile(*traits_, sc, legs_.size(), this->world(), metric_);
  } catch (const std::invalid_argument& e) {
    throw InputError(sc.file, 0, 0,
                     std::string("the performance profile for this robot speed and these "
                                 "planning costs is not valid (") +
                         e.what() + "): check the scenario's magnitudes");
  }
}

const LegOrderModel& ResolvedScenario::model(ProfileVariant variant) const {
  const std::optional<LegOrderModel>& m = models_[index_of(variant)];
  if (!m)
    throw std::logic_error("ResolvedScenario: scheduler " + scenario_.scheduler +
                           " keeps the given order; its improved-order model was not resolved");
  return *m;
}

namespace {

std::string profile_text(const scheduling::PathProfile& p) {
  std::string text = fmt::format("complete_at {}", p.complete_at());
  for (const auto& b : p.breakpoints()) text += fmt::format(" ({}, {})", b.x, b.y);
  return text;
}

std::string numbers(const std::vector<double>& values) {
  std::string text;
  for (const double v : values) text += fmt::format("{}{}", text.empty() ? "" : ", ", v);
  return "[" + text + "]";
}

std::string spread_text(const LegSpread& spread) {
  std::string text =
      "bounds " + numbers(spread.class_bounds) + " budgets " + numbers(spread.budgets);
  for (const auto& sample : spread.legs)
    for (const LegSpread::Leg& leg : sample)
      text += fmt::format(" ({} {} {})", leg.complete, leg.distance, numbers(leg.travel));
  return text;
}

std::string model_text(const LegOrderModel& m) {
  const std::string profile = profile_text(m.profile);
  std::string out =
      fmt::format("  profile: {} breakpoints, {}, {}\n", m.profile.breakpoints().size(),
                  FileCache::hash(profile), profile.substr(0, profile.find(" (")));
  if (m.classes) {
    std::string all;
    for (const auto& p : m.classes->profiles) all += profile_text(p) + "\n";
    out += fmt::format("  classes: bounds {}, {} profiles, {}\n", numbers(m.classes->bounds),
                       m.classes->profiles.size(), FileCache::hash(all));
  } else {
    out += "  classes: none\n";
  }
  if (m.spread != nullptr) {
    std::size_t legs = 0;
    for (const auto& sample : m.spread->legs) legs += sample.size();
    out += fmt::format("  spread: {} legs in {} classes, {} budgets, {}\n", legs,
                       m.spread->legs.size(), m.spread->budgets.size(),
                       FileCache::hash(spread_text(*m.spread)));
  } else {
    out += "  spread: none\n";
  }
  return out;
}

std::string world_text(const World& w) {
  std::string cells;
  for (int y = 0; y < w.grid.height(); ++y)
    for (int x = 0; x < w.grid.width(); ++x) cells += w.grid.blocked({x, y}) ? '#' : '.';
  std::string places = fmt::format("({}, {})", w.start.x, w.start.y);
  for (const Cell& c : w.deliveries) places += fmt::format(" ({}, {})", c.x, c.y);
  return fmt::format("world: {} x {}, {} deliveries, cells {}, places {}\n", w.grid.width(),
                     w.grid.height(), w.deliveries.size(), FileCache::hash(cells),
                     FileCache::hash(places));
}

}  // namespace

std::string describe(const ResolvedScenario& r) {
  const Scenario& s = r.scenario();
  std::string out =
      fmt::format("scheduler: {} (id {})\n", r.traits().name, static_cast<int>(r.traits().id));
  out += fmt::format("seed {}, planner {}, expansion cost {}, speed {}\n", s.seed, s.planner,
                     s.expansion_cost, s.speed);
  out += r.world() != nullptr ? world_text(*r.world()) : "world: none (abstract)\n";
  const LegMetric& metric = r.metric();
  out += metric.uses_landmarks()
             ? fmt::format("metric: landmarks ({})\n", metric.landmarks()->count())
             : std::string("metric: manhattan\n");
  out += fmt::format("legs: {}\n", numbers(r.legs()));
  for (const auto variant :
       {scheduling::ProfileVariant::given_order, scheduling::ProfileVariant::improved_order}) {
    const bool improved = variant == scheduling::ProfileVariant::improved_order;
    out += improved ? "improved order:" : "given order:";
    if (improved && r.traits().profile != variant) {
      out += " not resolved (the scheduler keeps the given order)\n";
      continue;
    }
    out += "\n" + model_text(r.model(variant));
  }
  if (const auto& t = r.tour()) {
    std::string lambdas, lengths;
    for (const auto& p : t->lambda_table()) lambdas += fmt::format(" {}:{}", p.n, p.lambda);
    for (const auto& p : t->optimal_lengths()) lengths += fmt::format(" {}:{}", p.n, p.length);
    const std::size_t n = r.legs().size() + 1;
    out += fmt::format("tour: optimal_length {}, exchange_time {}, lambda {}, table {}, D* {}\n",
                       t->optimal_length(), t->exchange_time(),
                       t->calibrated_for(n) ? fmt::format("{}", t->lambda_for(n)) : "-",
                       FileCache::hash(lambdas), FileCache::hash(lengths));
  } else {
    out += "tour: none\n";
  }
  return out;
}

}  // namespace courier
