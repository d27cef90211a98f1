#include "tools/runs/planning.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "planners/spanning_tree.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/closed_loop.hpp"
#include "sim/deliberation_plan.hpp"
#include "sim/input_error.hpp"
#include "tools/runs/prediction_interval.hpp"
#include "tools/runs/user_rescheduler.hpp"
#include "tools/scenario/default_profile.hpp"

namespace courier {

namespace {

// The profile variant the scenario's scheduler plans with: pr2 and pr3 drive
// the improved tour's legs (default_profile.hpp).
scheduling::ProfileVariant variant_of(const Scenario& s) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(s.scheduler);
  return t != nullptr ? t->profile : scheduling::ProfileVariant::given_order;
}

// The profile file whose measurements go with scenario_profile: its own, or
// the built-in's; null for an inline profile (nothing was measured).
const ProfileFile* measured_file(const Scenario& s) {
  if (s.profile_file) return s.profile_file.get();
  if (s.profile || s.abstract()) return nullptr;
  return &default_profile_file();
}

// Closed loop in the given order: it gets back what a complete plan leaves of
// its allotment, so it plans each leg on its expected-use profile
// (leg_spread.hpp). pr2-cl and pr3-cl drive the improved tour, whose legs the
// spread (measured in the random order) does not describe.
bool plans_expected_use(const scheduling::SchedulerTraits* t) {
  return t != nullptr && t->closed_loop() && t->profile == scheduling::ProfileVariant::given_order;
}

}  // namespace

scheduling::PathProfile scenario_profile(const Scenario& s) {
  return scenario_profile(s, variant_of(s));
}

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

std::vector<scheduling::PathProfile> scenario_leg_profiles(const Scenario& s,
                                                           const std::vector<double>& legs) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(s.scheduler);
  if (t == nullptr || !t->make_per_leg) return {};
  const std::optional<ProfileClasses> classes = scenario_profile_classes(s, t->profile);
  const LegSpread* spread = plans_expected_use(t) ? scenario_spread(s) : nullptr;
  if (!classes && spread == nullptr) return {};
  const scheduling::PathProfile pooled = scenario_profile(s);
  std::vector<scheduling::PathProfile> profiles;
  for (const double d : legs) {
    const scheduling::PathProfile& own = classes ? classes->of(d) : pooled;
    profiles.push_back(spread != nullptr
                           ? scheduling::expected_use_profile(*spread, own, s.expansion_cost, d)
                           : own);
  }
  return profiles;
}

const LegSpread* scenario_spread(const Scenario& s) { return scenario_spread(s, variant_of(s)); }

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

Prediction scenario_prediction(const Scenario& s, scheduling::Schedule schedule) {
  const auto expected = std::count_if(schedule.legs.begin(), schedule.legs.end(),
                                      [](const scheduling::LegPlan& leg) { return leg.expected; });
  const std::vector<double> residuals =
      expected > 0 ? tour_residuals(s, static_cast<int>(expected) + 1) : std::vector<double>{};
  const scheduling::SchedulerTraits* traits = scheduling::find_scheduler(s.scheduler);
  const LegSpread* spread = scenario_spread(s);
  const std::optional<CompletionDraws> draws =
      completion_draws(schedule, spread, s.expansion_cost, scenario_profile(s),
                       scenario_leg_profiles(s, schedule_distances(schedule)),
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

std::vector<double> leg_distances(Cell start, const std::vector<Cell>& tour) {
  std::vector<double> legs;
  Cell from = start;
  for (Cell to : tour) {
    legs.push_back(manhattan(from, to));
    from = to;
  }
  return legs;
}

std::vector<double> tour_spanning_trees(Cell start, const std::vector<Cell>& deliveries) {
  std::vector<Cell> tour{start};
  tour.insert(tour.end(), deliveries.begin(), deliveries.end());
  std::vector<double> trees(tour.size() + 1, 0.0);
  for (std::size_t n = 2; n <= tour.size(); ++n) {
    const std::size_t first = tour.size() - n;
    const DistanceMatrix d = DistanceMatrix::from(static_cast<int>(n), [&](int i, int j) {
      return manhattan(tour[first + static_cast<std::size_t>(i)],
                       tour[first + static_cast<std::size_t>(j)]);
    });
    trees[n] = spanning_tree_length(d);
  }
  return trees;
}

std::optional<scheduling::TourProfile> scenario_tour_profile(const Scenario& s, std::size_t legs,
                                                             const World* world) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(s.scheduler);
  if (s.tour_profile || t == nullptr || !t->needs_tour_profile) return s.tour_profile;
  if (world == nullptr)
    throw InputError(s.file, 0, 0,
                     "scheduler " + s.scheduler +
                         " needs a 'tour_profile' {optimal_length, lambda, exchange_time}");
  const int locations = static_cast<int>(legs) + 1;
  const Grid& grid = world->grid;
  TourKnowledge known{grid.width(), grid.height(),
                      tour_spanning_trees(world->start, world->deliveries)};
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

scheduling::Schedule plan_legs(const Scenario& s, const std::vector<double>& legs,
                               const World* world) {
  std::optional<scheduling::PathProfile> profile, given_order;
  std::optional<scheduling::TourProfile> tour;
  std::vector<scheduling::PathProfile> leg_profiles;
  try {
    // The default profiles scale with speed and costs: extreme ones overflow.
    profile = scenario_profile(s);
    given_order = scenario_profile(s, scheduling::ProfileVariant::given_order);
    leg_profiles = scenario_leg_profiles(s, legs);
    tour = scenario_tour_profile(s, legs.size(), world);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, 0,
                     std::string("the performance profile for this robot speed and these "
                                 "planning costs is not valid (") +
                         e.what() + "): check the scenario's magnitudes");
  }
  scheduling::Schedule schedule;
  try {
    schedule =
        scheduling::make_schedule(s.scheduler, *profile, legs, tour, &*given_order, leg_profiles);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, 0, e.what());
  }
  check_finite(s, schedule);
  return schedule;
}

scheduling::Schedule plan_scenario(const Scenario& s, const World* world) {
  if (s.abstract()) return plan_legs(s, s.legs, nullptr);
  std::optional<World> built;
  if (world == nullptr) world = &built.emplace(build_world(s));
  return plan_legs(s, leg_distances(world->start, world->deliveries), world);
}

namespace {

// Each leg's profile by its length, from the scenario's classes; null without.
LegProfile leg_profile_for(const Scenario& s, scheduling::ProfileVariant variant) {
  std::optional<ProfileClasses> classes = scenario_profile_classes(s, variant);
  if (!classes) return nullptr;
  return [classes = std::make_shared<const ProfileClasses>(std::move(*classes))](double d) {
    return classes->of(d);
  };
}

}  // namespace

Replanner replanner_for(const Scenario& s) {
  return sched1_replanner(scenario_profile(s), leg_profile_for(s, variant_of(s)));
}

namespace {

// A leg length in the spread's class k (its classes are by upper bound).
double distance_in_class(const LegSpread& spread, std::size_t k) {
  const std::vector<double>& bounds = spread.class_bounds;
  return k < bounds.size() ? bounds[k] : bounds.empty() ? 1.0 : 2 * bounds.back();
}

// A rescheduler planning legs by their expected use, whose decisions give the
// legs not begun yet the allotment under which they are expected to use what
// Sched-1 set aside (allotment_for_use): each runs until its path is complete
// or that allotment ends, as its profile assumed. The search under way keeps
// its allotment unless `first` and it has not begun.
Rescheduler in_allotments(Rescheduler solve, std::shared_ptr<const LegSpread> spread,
                          double expansion_cost, bool first) {
  // Each class's complete costs, sorted once: asked for every open leg at
  // every decision.
  auto sorted = std::make_shared<std::vector<std::vector<double>>>();
  for (std::size_t k = 0; k < spread->legs.size(); ++k) {
    sorted->push_back(
        scheduling::complete_costs(*spread, expansion_cost, distance_in_class(*spread, k)));
    std::sort(sorted->back().begin(), sorted->back().end());
  }
  return [solve = std::move(solve), spread, sorted, first](const DecisionPoint& point) {
    Decision decision = solve(point);
    for (std::size_t i = 0; i < decision.allotments.size(); ++i) {
      if (i == 0 && !(first && point.work_done == 0)) continue;
      const double d = point.open_distances[i];
      decision.allotments[i] =
          scheduling::allotment_for_use((*sorted)[spread->class_of(d)], d, decision.allotments[i]);
    }
    return decision;
  };
}

// The calibration's measured legs of that order, shared by a rescheduler's
// functions; null when none were measured.
std::shared_ptr<const LegSpread> measured_legs(const Scenario& s,
                                               scheduling::ProfileVariant variant) {
  const LegSpread* measured = scenario_spread(s, variant);
  if (measured == nullptr || measured->empty()) return nullptr;
  return std::make_shared<const LegSpread>(*measured);
}

// The closed loop of scheduler `t` for legs whose profile is `variant`.
Rescheduler closed_loop(const Scenario& s, const scheduling::SchedulerTraits& t,
                        scheduling::ProfileVariant variant,
                        const std::shared_ptr<const LegSpread>& spread) {
  const scheduling::PathProfile profile = scenario_profile(s, variant);
  const LegProfile leg_profile = leg_profile_for(s, variant);
  IncompleteProfile incomplete;
  if (spread)
    incomplete = [spread, profile, leg_profile, cost = s.expansion_cost](double d, double work) {
      if (auto p = scheduling::incomplete_profile(*spread, profile, cost, d, work)) return *p;
      return (leg_profile ? leg_profile(d) : profile).after(work / d);
    };
  // The legs not begun yet: priced by the planning they will use.
  const bool use = spread && plans_expected_use(&t);
  LegProfile open_profile = leg_profile;
  if (use) {
    // One expected-use profile per pair of classes (the profile's of d, the
    // spread's of d), made once: every decision asks for every open leg.
    const std::optional<ProfileClasses> classes = scenario_profile_classes(s, variant);
    auto table = std::make_shared<std::vector<std::vector<scheduling::PathProfile>>>();
    const std::size_t own_classes = classes ? classes->profiles.size() : 1;
    for (std::size_t c = 0; c < own_classes; ++c) {
      table->emplace_back();
      for (std::size_t k = 0; k < spread->legs.size(); ++k)
        table->back().push_back(
            scheduling::expected_use_profile(*spread, classes ? classes->profiles[c] : profile,
                                             s.expansion_cost, distance_in_class(*spread, k)));
    }
    open_profile = [table, spread, classes](double d) {
      return (*table)[classes ? classes->class_of(d) : 0][spread->class_of(d)];
    };
  }
  if (t.monitor == scheduling::Monitor::none) {
    Rescheduler solve = sched1_rescheduler(profile, s.speed, std::move(incomplete), open_profile);
    if (!use) return solve;
    return in_allotments(std::move(solve), spread, s.expansion_cost, /*first=*/true);
  }
  Outlook outlook = [spread, profile, cost = s.expansion_cost](double d) {
    if (!spread) return std::optional<scheduling::SearchOutlook>();
    scheduling::SearchOutlook o = scheduling::search_outlook(*spread, profile, cost, d);
    if (o.work.empty()) return std::optional<scheduling::SearchOutlook>();
    return std::optional<scheduling::SearchOutlook>(std::move(o));
  };
  Rescheduler monitored =
      monitored_rescheduler(profile, s.speed, std::move(incomplete), std::move(outlook), t.monitor,
                            s.monitoring_cost, open_profile);
  if (!use) return monitored;
  // The monitor decides the search under way in work itself.
  return in_allotments(std::move(monitored), spread, s.expansion_cost, /*first=*/false);
}

}  // namespace

Rescheduler rescheduler_for(const Scenario& s) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(s.scheduler);
  if (t != nullptr)  // a closed loop registered from outside (user_rescheduler.hpp)
    if (const ReschedulerFactory user = registered_rescheduler(t->name)) return user(s);
  if (t == nullptr || !t->closed_loop()) return nullptr;
  // The given order's measured legs for every decision: what a search still
  // incomplete can expect is better sampled there (2-opt's short legs are
  // mostly complete early; with its legs pr2-cl and pr3-cl did worse).
  const auto given_order = scheduling::ProfileVariant::given_order;
  const std::shared_ptr<const LegSpread> spread = measured_legs(s, given_order);
  Rescheduler own = closed_loop(s, *t, t->profile, spread);
  if (t->profile == given_order) return own;
  // pr2-cl, pr3-cl: a Pr-III prefix (or a whole tour planned as given) keeps
  // the given order, and its legs their profile.
  Rescheduler given = closed_loop(s, *t, given_order, spread);
  return [own = std::move(own), given = std::move(given)](const DecisionPoint& point) {
    return point.given_order ? given(point) : own(point);
  };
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
  Json j{{"scheduler", s.scheduler}, {"predicted_completion", s.predicted_completion}};
  if (interval) j["prediction_interval"] = Json::array({(*interval)[0], (*interval)[1]});
  j["tour_improvement"] = {{"time", s.tour_improvement}};
  j["prefix"] = s.prefix;
  j["legs"] = legs;
  j["processor"] = processor;
  return j;
}

}  // namespace courier
