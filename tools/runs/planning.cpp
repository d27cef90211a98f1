#include "tools/runs/planning.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <stdexcept>

#include "planners/spanning_tree.hpp"
#include "scheduling/expected_use.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/closed_loop.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/improved_tour.hpp"
#include "sim/input_error.hpp"
#include "tools/io/scheduling_failure.hpp"
#include "tools/runs/closed_loop_forecast.hpp"
#include "tools/runs/prediction_interval.hpp"
#include "tools/runs/user_rescheduler.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/tour_distance.hpp"

namespace courier {

namespace {

// The profile file whose measurements go with scenario_profile: its own, or
// the built-in's; null for an inline profile (nothing was measured).
const ProfileFile* measured_file(const Scenario& s) {
  if (s.profile_file) return s.profile_file.get();
  if (s.profile || s.abstract()) return nullptr;
  return &default_profile_file();
}

// A closed loop gets back what a complete plan leaves of its allotment, so
// its up-front schedule sets aside the planning each leg is expected to use
// (expected_use.hpp): in the given order each leg on its expected-use
// profile; pr2-cl and pr3-cl, which plan the expected improved tour, with
// each class of leg length's (make_by_length, expected_use_by_length).
bool plans_expected_use(const scheduling::SchedulerTraits* t) {
  return t != nullptr && t->closed_loop() &&
         (t->profile == scheduling::ProfileVariant::given_order || t->make_by_length);
}

std::optional<scheduling::LengthProfiles> expected_use_by_length(
    const ResolvedScenario& r, scheduling::ProfileVariant variant);

}  // namespace

scheduling::PathProfile scenario_profile(const Scenario& s, scheduling::ProfileVariant variant) {
  if (s.auto_profile && !s.profile_file)
    throw std::logic_error("scenario_profile: `profile: auto` was not resolved (auto_profile.hpp)");
  const bool improved = variant == scheduling::ProfileVariant::improved_order;
  if (s.profile_file) return s.profile_file->path_profile(s.expansion_cost, s.speed, improved);
  if (s.profile) return *s.profile;
  if (s.abstract())
    throw InputError(s.file, 0, 0,
                     "an abstract scenario needs a 'profile' (paper or breakpoints form)");
  return default_path_profile(s.expansion_cost, s.speed, improved);
}

std::optional<ProfileClasses> scenario_profile_classes(const Scenario& s,
                                                       scheduling::ProfileVariant variant) {
  const ProfileFile* file = measured_file(s);
  if (file == nullptr) return std::nullopt;
  const bool improved = variant == scheduling::ProfileVariant::improved_order;
  const std::optional<ProfileClasses>& measured =
      improved && file->improved_profile ? file->improved_classes : file->classes;
  if (!measured) return std::nullopt;
  ProfileClasses classes{measured->bounds, {}};
  for (const scheduling::PathProfile& p : measured->profiles)
    classes.profiles.push_back(file->rescaled(p, s.expansion_cost, s.speed));
  return classes;
}

std::vector<scheduling::PathProfile> scenario_leg_profiles(const ResolvedScenario& r,
                                                           const std::vector<double>& legs) {
  const scheduling::SchedulerTraits& t = r.traits();
  // pr2-cl, pr3-cl: each leg on its class's expected-use profile of the
  // row's order; a Pr-III prefix on the given order's. The prefix is what
  // `legs` shares, from the first, with the scenario's given legs (the
  // expected improved tour's legs are the tour model's, never a given one).
  if (t.make_by_length && plans_expected_use(&t)) {
    const std::optional<scheduling::LengthProfiles> own = expected_use_by_length(r, t.profile);
    const std::optional<scheduling::LengthProfiles> given =
        expected_use_by_length(r, scheduling::ProfileVariant::given_order);
    std::vector<scheduling::PathProfile> profiles;
    if (!own || !given) return profiles;
    std::size_t prefix = 0;
    if (t.make_with_given_order)
      while (prefix < legs.size() && prefix < r.legs().size() && legs[prefix] == r.legs()[prefix])
        ++prefix;
    for (std::size_t i = 0; i < legs.size(); ++i)
      profiles.push_back((i < prefix ? *given : *own).of(legs[i]));
    return profiles;
  }
  if (!t.make_per_leg) return {};
  const LegOrderModel& model = r.model();
  const std::optional<ProfileClasses>& classes = model.classes;
  const LegSpread* spread = plans_expected_use(&t) ? model.spread : nullptr;
  if (!classes && spread == nullptr) return {};
  std::vector<scheduling::PathProfile> profiles;
  for (const double d : legs) {
    const scheduling::PathProfile& own = classes ? classes->of(d) : model.profile;
    profiles.push_back(spread != nullptr ? scheduling::expected_use_profile(
                                               *spread, own, r.scenario().expansion_cost, d)
                                         : own);
  }
  return profiles;
}

const LegSpread* scenario_spread(const Scenario& s, scheduling::ProfileVariant variant) {
  const ProfileFile* file = measured_file(s);
  if (file == nullptr) return nullptr;
  if (variant == scheduling::ProfileVariant::improved_order && file->improved_spread)
    return &*file->improved_spread;
  return file->spread ? &*file->spread : nullptr;
}

namespace {

// Where the prediction is the schedule's own timeline and a leg departs at
// the later of the robot's arrival and its plan's end, planned while the
// robot drives (pr1 and its closed loops). Greedy and plan-first wait for
// planning alone; pr2's and pr3's up-front prediction is Sched-2's.
bool departs_at_later_of_two(const scheduling::SchedulerTraits* t) {
  return t != nullptr && t->departs_at_later_of_two;
}

// The spread of the tour model's D* for an expected improved tour of
// `locations` locations: the residual quantiles of the file whose tour model
// scenario_tour_profile uses. None for an inline tour profile or an abstract
// scenario (whose D* is not conditioned on where the locations are).
std::vector<double> tour_residuals(const Scenario& s, int locations) {
  if (s.tour_profile || s.abstract()) return {};
  for (const auto& file : {s.tour_file, s.profile_file})
    if (file && !file->kappa.empty()) return file->tour_residuals(locations);
  return default_profile_file().tour_residuals(locations);
}

}  // namespace

namespace {

// A closed loop's up-front figures: the mean of its policy replayed on the
// draws, each leg's mean begin and end (closed_loop_forecast.hpp).
std::optional<Prediction> closed_loop_prediction(const ResolvedScenario& r,
                                                 scheduling::Schedule& schedule,
                                                 std::span<const double> residuals) {
  const LegSpread* spread = r.model().spread;
  const std::shared_ptr<const scheduling::ClosedLoopPolicy> policy = closed_loop_policy(r);
  if (policy == nullptr || spread == nullptr) return std::nullopt;
  const int draws =
      policy->rule().monitor == scheduling::Monitor::none ? kForecastDraws : kMonitorForecastDraws;
  const std::optional<ClosedLoopForecast> forecast = closed_loop_forecast(
      *policy, schedule, *spread, r.model().profile, r.scenario().expansion_cost, residuals, draws);
  if (!forecast) return std::nullopt;
  for (std::size_t i = 0; i < schedule.legs.size(); ++i) {
    schedule.legs[i].begin = forecast->begin[i];
    schedule.legs[i].end = forecast->end[i];
  }
  schedule.predicted_completion = forecast->completion;
  return Prediction{std::move(schedule), forecast->interval};
}

}  // namespace

Prediction scenario_prediction(const ResolvedScenario& r, scheduling::Schedule schedule) {
  const Scenario& s = r.scenario();
  const auto expected = std::count_if(schedule.legs.begin(), schedule.legs.end(),
                                      [](const scheduling::LegPlan& leg) { return leg.expected; });
  const std::vector<double> residuals =
      expected > 0 ? tour_residuals(s, static_cast<int>(expected) + 1) : std::vector<double>{};
  if (std::optional<Prediction> closed = closed_loop_prediction(r, schedule, residuals))
    return std::move(*closed);
  const scheduling::SchedulerTraits* traits = &r.traits();
  const LegSpread* spread = r.model().spread;
  const std::optional<CompletionDraws> draws =
      completion_draws(schedule, spread, s.expansion_cost, r.model().profile,
                       scenario_leg_profiles(r, schedule_distances(schedule)),
                       plans_expected_use(traits) && spread != nullptr, residuals);
  if (!draws) return {std::move(schedule), std::nullopt};
  if (departs_at_later_of_two(traits)) {
    // Each leg keeps its expected travel and waits as the draws expect.
    double arrival = 0;
    for (std::size_t i = 0; i < schedule.legs.size(); ++i) {
      scheduling::LegPlan& leg = schedule.legs[i];
      const double travel = leg.end - leg.begin;
      leg.begin = arrival + draws->waits[i];
      leg.end = leg.begin + travel;
      arrival = leg.end;
    }
    schedule.predicted_completion = arrival;
  }
  return {std::move(schedule), draws->interval};
}

std::vector<double> schedule_distances(const scheduling::Schedule& schedule) {
  std::vector<double> d;
  for (const scheduling::LegPlan& leg : schedule.legs) d.push_back(leg.distance);
  return d;
}

std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour,
                                  const LegMetric& metric) {
  std::vector<double> legs;
  Cell from = start;
  for (Cell to : tour) {
    legs.push_back(metric(from, to));
    from = to;
  }
  return legs;
}

std::vector<double> tour_spanning_trees(Cell start, const std::vector<Cell>& deliveries,
                                        const LegMetric& metric) {
  std::vector<Cell> tour{start};
  tour.insert(tour.end(), deliveries.begin(), deliveries.end());
  std::vector<double> trees(tour.size() + 1, 0.0);
  for (std::size_t n = 2; n <= tour.size(); ++n) {
    const std::size_t first = tour.size() - n;
    trees[n] =
        spanning_tree_length(tour_distances(std::span<const Cell>(tour).subspan(first), metric));
  }
  return trees;
}

std::optional<scheduling::TourProfile> scenario_tour_profile(
    const scheduling::SchedulerTraits& scheduler, const Scenario& s, std::size_t legs,
    const World* world, const LegMetric& metric) {
  if (s.tour_profile || !scheduler.needs_tour_profile) return s.tour_profile;
  if (world == nullptr)
    throw InputError(s.file, 0, 0,
                     "scheduler " + s.scheduler +
                         " needs a 'tour_profile' {optimal_length, lambda, exchange_time}");
  const int locations = static_cast<int>(legs) + 1;
  const Grid& grid = world->grid;
  TourKnowledge known{grid.width(), grid.height(),
                      tour_spanning_trees(world->start, world->deliveries, metric)};
  // A profile file's tour model: `tour_profile: {file}`, or auto's.
  for (const auto& file : {s.tour_file, s.profile_file}) {
    if (!file || file->kappa.empty()) continue;
    if (auto tour = file->tour_for(locations, s.exchange_cost, known)) return tour;
    // An auto profile is named by what it was calibrated for, never by its
    // cache entry.
    const bool automatic = s.auto_profile && file == s.profile_file;
    const std::string which =
        automatic ? "`profile: auto`'s calibration for this world" : "the profile " + file->name;
    throw InputError(
        s.file, 0, 0,
        "the tour model of " + which + " covers " + std::to_string(file->kappa.front().first) +
            ".." + std::to_string(file->kappa.back().first) + " locations, not " +
            std::to_string(locations) +
            "; give a tour_profile, or calibrate one: courier calibrate --scenario " + s.file +
            " --max-locations " + std::to_string(locations) + " --out PROFILE.yaml",
        InputError::Kind::uncalibrated);
  }
  // Grid scenarios: the calibrated model for the world's size.
  if (!default_tour_calibrated(locations))
    throw InputError(s.file, 0, 0,
                     "no calibrated tour model for " + std::to_string(locations) +
                         " locations (the built-in profile covers " + default_tour_coverage() +
                         "); give a tour_profile",
                     InputError::Kind::uncalibrated);
  return default_tour_profile(locations, grid.width(), grid.height(), s.exchange_cost,
                              std::move(known.suffix_trees));
}

namespace {

// A figure of the schedule that overflowed (huge legs, a tiny speed, huge
// costs) is an error naming the scenario, never a printed inf or NaN.
void check_finite(const Scenario& s, const scheduling::Schedule& schedule) {
  auto check = [&s](double value, const std::string& what) {
    if (!std::isfinite(value))
      throw InputError(
          s.file, 0, 0,
          "the predicted " + what + " is not finite (overflow): check the scenario's magnitudes",
          InputError::Kind::value);
  };
  for (std::size_t i = 0; i < schedule.legs.size(); ++i) {
    const scheduling::LegPlan& leg = schedule.legs[i];
    const std::string name = "leg " + std::to_string(i + 1);
    check(leg.deliberation, name + " deliberation");
    check(leg.begin, name + " begin");
    check(leg.end, name + " end");
  }
  for (const scheduling::Slice& slice : schedule.processor) {
    check(slice.start, "processor slice start");
    check(slice.end, "processor slice end");
  }
  check(schedule.tour_improvement, "tour improvement time");
  check(schedule.predicted_completion, "completion");
}

}  // namespace

namespace {

// The profiles by class of leg length a closed loop prices the legs it has
// not begun with (closed_loop_policy): every class of the order's profile
// classes and of the measured legs' classes of d (those of the given order,
// which every decision reads) has its profile in the planning legs of that
// class are expected to use, as ClosedLoopModel::open_profile. Nothing
// without measured legs or an expansion cost (the loop then prices by
// allotment too).
std::optional<scheduling::LengthProfiles> expected_use_by_length(
    const ResolvedScenario& r, scheduling::ProfileVariant variant) {
  const LegSpread* spread = r.model(scheduling::ProfileVariant::given_order).spread;
  const double cost = r.scenario().expansion_cost;
  if (spread == nullptr || spread->empty() || !(cost > 0)) return std::nullopt;
  const LegOrderModel& model = r.model(variant);
  scheduling::LengthProfiles by_length{spread->class_bounds, {}};
  if (model.classes)
    by_length.bounds.insert(by_length.bounds.end(), model.classes->bounds.begin(),
                            model.classes->bounds.end());
  std::vector<double>& bounds = by_length.bounds;
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  for (std::size_t c = 0; c <= bounds.size(); ++c) {
    // A length in class c (its upper bound; past the last one, twice it).
    const double d = c < bounds.size() ? bounds[c] : bounds.empty() ? 1.0 : 2 * bounds.back();
    const scheduling::PathProfile& own = model.classes ? model.classes->of(d) : model.profile;
    by_length.profiles.push_back(scheduling::expected_use_profile(*spread, own, cost, d));
  }
  return by_length;
}

// The schedule of a closed loop that plans the expected improved tour
// (make_by_length) priced by expected use; nothing for other rows, or
// without measured legs.
std::optional<scheduling::Schedule> expected_use_schedule(const ResolvedScenario& r) {
  const scheduling::SchedulerTraits& t = r.traits();
  if (!t.make_by_length || !plans_expected_use(&t)) return std::nullopt;
  std::optional<scheduling::LengthProfiles> own = expected_use_by_length(r, t.profile);
  std::optional<scheduling::LengthProfiles> given =
      expected_use_by_length(r, scheduling::ProfileVariant::given_order);
  if (!own || !given) return std::nullopt;
  return scheduling::make_schedule(t, *own, *given, r.legs(), r.tour());
}

}  // namespace

scheduling::Schedule plan_scenario(const ResolvedScenario& r) {
  const Scenario& s = r.scenario();
  std::vector<scheduling::PathProfile> leg_profiles;
  try {
    // The default profiles scale with speed and costs: extreme ones overflow.
    // (A row planning by length makes its own: expected_use_schedule.)
    if (!r.traits().make_by_length) leg_profiles = scenario_leg_profiles(r, r.legs());
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, 0,
                     std::string("the performance profile for this robot speed and these "
                                 "planning costs is not valid (") +
                         e.what() + "): check the scenario's magnitudes");
  }
  scheduling::Schedule schedule;
  try {
    if (std::optional<scheduling::Schedule> by_use = expected_use_schedule(r))
      schedule = std::move(*by_use);
    else
      schedule = scheduling::make_schedule(
          r.traits(), r.model().profile, r.legs(), r.tour(),
          &r.model(scheduling::ProfileVariant::given_order).profile, leg_profiles);
  } catch (const scheduling::SchedulingError& e) {
    throw input_error(s.file, e);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, 0, e.what());
  }
  check_finite(s, schedule);
  return schedule;
}

namespace {

// Each leg's profile by its length, from the model's classes; null without.
LegProfile leg_profile_for(const LegOrderModel& model) {
  if (!model.classes) return nullptr;
  return [classes = std::make_shared<const ProfileClasses>(*model.classes)](double d) {
    return classes->of(d);
  };
}

}  // namespace

Replanner replanner_for(const ResolvedScenario& r) {
  return sched1_replanner(r.model().profile, leg_profile_for(r.model()));
}

namespace {

// The closed-loop model of the scenario's scheduler for legs whose profile is
// `variant`, from the scenario's resolved values: the profile and classes of
// that order, and `spread`, the measured legs every decision's statistics
// come from. Every closed loop prices the legs it has not begun by the
// planning they are expected to use, as it gets back what a complete plan
// leaves of an allotment (pr2-cl and pr3-cl on the improved tour's legs too).
std::shared_ptr<const scheduling::ClosedLoopModel> closed_loop_model(
    const ResolvedScenario& r, scheduling::ProfileVariant variant,
    const std::shared_ptr<const LegSpread>& spread) {
  const Scenario& s = r.scenario();
  const LegOrderModel& model = r.model(variant);
  scheduling::ClosedLoopModel::Inputs in{.profile = model.profile,
                                         .spread = spread,
                                         .expansion_cost = s.expansion_cost,
                                         .speed = s.speed,
                                         .expected_use = spread != nullptr};
  if (model.classes) {
    in.class_bounds = model.classes->bounds;
    in.class_profiles = model.classes->profiles;
  }
  return std::make_shared<const scheduling::ClosedLoopModel>(std::move(in));
}

}  // namespace

std::shared_ptr<const scheduling::ClosedLoopPolicy> closed_loop_policy(const ResolvedScenario& r) {
  const scheduling::SchedulerTraits* t = &r.traits();
  if (!t->closed_loop() || registered_rescheduler(t->id)) return nullptr;
  // The given order's measured legs for every decision: what a search still
  // incomplete can expect is better sampled there (2-opt's short legs are
  // mostly complete early; with its legs pr2-cl and pr3-cl did worse).
  const auto given_order = scheduling::ProfileVariant::given_order;
  const LegSpread* measured = r.model(given_order).spread;
  std::shared_ptr<const LegSpread> spread;
  if (measured != nullptr && !measured->empty())
    spread = std::make_shared<const LegSpread>(*measured);
  const ClosedLoopPolicy rule{.monitor = t->monitor,
                              .monitoring_cost = r.scenario().monitoring_cost};
  auto own = closed_loop_model(r, t->profile, spread);
  // pr2-cl, pr3-cl: a Pr-III prefix (or a whole tour planned as given) keeps
  // the given order, and its legs their profile.
  auto given = t->profile == given_order ? nullptr : closed_loop_model(r, given_order, spread);
  return std::make_shared<const scheduling::ClosedLoopPolicy>(std::move(own), rule,
                                                              std::move(given));
}

Rescheduler rescheduler_for(const ResolvedScenario& r) {
  // A closed loop registered from outside (user_rescheduler.hpp).
  if (const ReschedulerFactory user = registered_rescheduler(r.traits().id)) return user(r);
  if (std::shared_ptr<const scheduling::ClosedLoopPolicy> policy = closed_loop_policy(r))
    return ClosedLoopRescheduler(std::move(policy));
  return nullptr;
}

Json schedule_json(const scheduling::Schedule& s,
                   const std::optional<std::array<double, 2>>& interval) {
  Json legs = Json::array();
  for (const auto& leg : s.legs) {
    Json j{{"distance", leg.distance},
           {"deliberation", leg.deliberation},
           {"begin", leg.begin},
           {"end", leg.end}};
    if (leg.expected) j["expected"] = true;
    if (leg.until_complete) j["until_complete"] = true;  // deliberation is the expected cost
    legs.push_back(j);
  }
  Json processor = Json::array();
  for (const auto& slice : s.processor) {
    Json j{{"kind", slice.kind == scheduling::SliceKind::path ? "path" : "tour"}};
    if (slice.kind == scheduling::SliceKind::path) j["leg"] = slice.leg + 1;
    j["start"] = slice.start;
    j["end"] = slice.end;
    processor.push_back(j);
  }
  Json j{{"scheduler", std::string(scheduling::traits(s.scheduler).name)},
         {"predicted_completion", s.predicted_completion}};
  if (interval) j["prediction_interval"] = Json::array({(*interval)[0], (*interval)[1]});
  j["tour_improvement"] = {{"time", s.tour_improvement}};
  j["prefix"] = s.prefix;
  j["legs"] = legs;
  j["processor"] = processor;
  return j;
}

}  // namespace courier
