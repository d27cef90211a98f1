// A scenario resolved once: what it means for planning, derived from its
// settings a single time and then only read. Opened by
// tools/experiments/opened_scenario.hpp (run, plan, step, the soak, Python)
// and per trial by compare; read by planning.hpp (the schedule, the
// prediction, the replanner, the rescheduler) and prepared_run.hpp.
//
// Why: each of those used to re-derive the profile, its classes and spread
// from the scenario, and look its scheduler up by name, at every question.
// Immutable after construction, so threads may share one.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/scheduler.hpp"
#include "scheduling/tour_profile.hpp"
#include "sim/leg_metric.hpp"
#include "sim/world.hpp"
#include "tools/scenario/leg_spread.hpp"
#include "tools/scenario/profile_classes.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

// The model of legs in one order (scheduling::ProfileVariant), rescaled to
// the scenario's expansion cost and speed (planning.hpp, scenario_profile).
struct LegOrderModel {
  scheduling::PathProfile profile;
  std::optional<ProfileClasses> classes;  // by leg length; none for an inline profile
  const LegSpread* spread = nullptr;      // measured single legs; null for an inline profile
};

class ResolvedScenario {
 public:
  // `s`: its overrides applied and `profile: auto` resolved
  // (tools/experiments/auto_profile.hpp). `world`: build_world(s) when the
  // caller built it; a grid scenario's is built here otherwise. Throws
  // InputError for an unknown scheduler, an abstract scenario without a
  // profile, magnitudes whose profile is not valid, and a tour model pr2 or
  // pr3 lacks (planning.hpp, scenario_tour_profile).
  explicit ResolvedScenario(Scenario s, std::optional<World> world = std::nullopt);

  const Scenario& scenario() const { return scenario_; }
  const scheduling::SchedulerTraits& traits() const { return *traits_; }
  const World* world() const { return world_ ? &*world_ : nullptr; }
  // The distance its legs are judged by (tools/scenario/scenario_metric.hpp):
  // the landmark bound on maps, else Manhattan; Manhattan when abstract.
  const LegMetric& metric() const { return metric_; }
  // The legs it plans: an abstract scenario's, or its world's initial tour's.
  const std::vector<double>& legs() const { return legs_; }
  // Resolved for the given order and the scheduler's own (traits().profile);
  // std::logic_error for the improved order of a scheduler that keeps the
  // given one.
  const LegOrderModel& model(scheduling::ProfileVariant variant) const;
  const LegOrderModel& model() const { return model(traits_->profile); }
  // The tour model of a scheduler that improves the tour; else the
  // scenario's tour_profile, if any.
  const std::optional<scheduling::TourProfile>& tour() const { return tour_; }

 private:
  Scenario scenario_;
  const scheduling::SchedulerTraits* traits_;
  std::optional<World> world_;
  LegMetric metric_;
  std::vector<double> legs_;
  std::array<std::optional<LegOrderModel>, 2> models_;  // by ProfileVariant
  std::optional<scheduling::TourProfile> tour_;
};

// A few lines naming everything resolved (the scheduler's row, the world's
// hash, per leg order the profile, classes and spread, the tour model), so
// that two openings can be compared: `--resolved` of run, plan and compare,
// and Python's _resolved.
std::string describe(const ResolvedScenario& r);

}  // namespace courier
