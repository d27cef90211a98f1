#include "scheduling/scheduler.hpp"

#include <deque>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>

#include "scheduling/baselines.hpp"
#include "scheduling/pr3.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"
#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {

namespace {

using Tour = std::optional<TourProfile>;

Schedule make_none(const PathProfile& p, std::span<const double> legs, const Tour&) {
  return schedule_none(p, legs);
}
Schedule make_plan_first(const PathProfile& p, std::span<const double> legs, const Tour&) {
  return schedule_plan_first(p, legs);
}
Schedule make_greedy(const PathProfile& p, std::span<const double> legs, const Tour&) {
  return schedule_greedy(p, legs);
}
Schedule make_pr1(const PathProfile& p, std::span<const double> legs, const Tour&) {
  return sched1(p, legs);
}
Schedule make_pr1_per_leg(std::span<const PathProfile> profiles, std::span<const double> legs) {
  return sched1(profiles, legs);
}
Schedule make_pr2(const PathProfile& p, std::span<const double> legs, const Tour& tour) {
  return sched2(p, legs, *tour);
}
Schedule make_pr3(const PathProfile& p, std::span<const double> legs, const Tour& tour) {
  return pr3(p, legs, *tour);
}
Schedule make_pr3_given_order(const PathProfile& p, const PathProfile& given,
                              std::span<const double> legs, const Tour& tour) {
  return pr3(p, given, legs, *tour);
}

Schedule make_pr2_by_length(const LengthProfiles& p, const LengthProfiles&,
                            std::span<const double> legs, const Tour& tour) {
  return sched2(p, legs, *tour);
}
Schedule make_pr3_by_length(const LengthProfiles& p, const LengthProfiles& given,
                            std::span<const double> legs, const Tour& tour) {
  return pr3(p, given, legs, *tour);
}

constexpr auto kGiven = ProfileVariant::given_order;
constexpr auto kImproved = ProfileVariant::improved_order;

// Built on first use (rows hold std::functions), so registration from static
// initialisers is safe.
const std::vector<SchedulerTraits>& builtin() {
  static const std::vector<SchedulerTraits> table{
      {.id = SchedulerId::none,
       .name = "none",
       .help = "no path planning: the fallback navigator drives every leg",
       .baseline = true,
       .make = make_none},
      {.id = SchedulerId::plan_first,
       .name = "plan-first",
       .help = "plan every path to completion, then drive (planning pipelined before departure)",
       .baseline = true,
       .plans_until_complete = true,
       .plans_everything_first = true,
       .departs_at_later_of_two = false,
       .make = make_plan_first},
      {.id = SchedulerId::greedy,
       .name = "greedy",
       .help = "plan each leg's path to completion on arrival at its start, then drive it",
       .baseline = true,
       .plans_until_complete = true,
       .departs_after_arrival = true,
       .departs_at_later_of_two = false,
       .make = make_greedy},
      {.id = SchedulerId::pr1,
       .name = "pr1",
       .help = "Sched-1: optimal deliberation for the fixed tour (Pr-I)",
       .make = make_pr1,
       .make_per_leg = make_pr1_per_leg},
      {.id = SchedulerId::pr2,
       .name = "pr2",
       .help = "Sched-2: improve the tour with 2-opt first, then Sched-1 (Pr-II)",
       .needs_tour_profile = true,
       .departs_at_later_of_two = false,
       .profile = kImproved,
       .make = make_pr2},
      {.id = SchedulerId::pr3,
       .name = "pr3",
       .help = "Pr-III: plan a prefix first, improve the rest of the tour meanwhile",
       .needs_tour_profile = true,
       .departs_at_later_of_two = false,
       .profile = kImproved,
       .make = make_pr3,
       .make_with_given_order = make_pr3_given_order},
      {.id = SchedulerId::pr1_cl,
       .name = "pr1-cl",
       .help = "pr1 closed loop: Sched-1 solved again at every arrival and every end of a slice",
       .make = make_pr1,
       .closed_loop_of = SchedulerId::pr1,
       .make_per_leg = make_pr1_per_leg},
      {.id = SchedulerId::pr2_cl,
       .name = "pr2-cl",
       .help = "pr2 closed loop: after tour improvement, Sched-1 solved again at every decision "
               "point",
       .needs_tour_profile = true,
       .departs_at_later_of_two = false,
       .profile = kImproved,
       .make = make_pr2,
       .closed_loop_of = SchedulerId::pr2,
       .make_by_length = make_pr2_by_length},
      {.id = SchedulerId::pr3_cl,
       .name = "pr3-cl",
       .help = "pr3 closed loop: the prefix as pr3, then Sched-1 solved again at every decision "
               "point",
       .needs_tour_profile = true,
       .departs_at_later_of_two = false,
       .profile = kImproved,
       .make = make_pr3,
       .make_with_given_order = make_pr3_given_order,
       .closed_loop_of = SchedulerId::pr3,
       .make_by_length = make_pr3_by_length},
      {.id = SchedulerId::pr1_dp,
       .name = "pr1-dp",
       .help = "pr1-cl with a dynamic-programming monitor: plan on while the search's outlook pays",
       .make = make_pr1,
       .closed_loop_of = SchedulerId::pr1,
       .monitor = Monitor::dp,
       .make_per_leg = make_pr1_per_leg},
      {.id = SchedulerId::pr1_voc,
       .name = "pr1-voc",
       .help = "pr1-cl with the myopic rule: plan on while the next increment is worth its cost",
       .make = make_pr1,
       .closed_loop_of = SchedulerId::pr1,
       .monitor = Monitor::myopic,
       .make_per_leg = make_pr1_per_leg},
  };
  return table;
}

// Registered rows own their name and help; a deque never moves its elements,
// so the pointers find_scheduler hands out stay valid.
struct Registered {
  std::string name, help;
  SchedulerTraits traits;
};

struct Registry {
  std::shared_mutex mutex;
  std::deque<Registered> rows;
};

Registry& registry() {
  static Registry r;
  return r;
}

bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
          c == '_' || c == '.'))
      return false;
  return true;
}

}  // namespace

std::vector<SchedulerTraits> schedulers() {
  std::vector<SchedulerTraits> all = builtin();
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const Registered& row : r.rows) all.push_back(row.traits);
  return all;
}

const SchedulerTraits* find_scheduler(std::string_view name) {
  for (const SchedulerTraits& t : builtin())
    if (t.name == name) return &t;
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const Registered& row : r.rows)
    if (row.traits.name == name) return &row.traits;
  return nullptr;
}

const SchedulerTraits& traits(SchedulerId id) {
  for (const SchedulerTraits& t : builtin())
    if (t.id == id) return t;
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const Registered& row : r.rows)
    if (row.traits.id == id) return row.traits;
  throw std::logic_error("scheduler id missing from the table");
}

std::string scheduler_list() {
  std::string known;
  for (const SchedulerTraits& t : schedulers())
    known += (known.empty() ? "" : ", ") + std::string(t.name);
  return known;
}

SchedulerId register_scheduler(const SchedulerTraits& traits) {
  const std::string name(traits.name);
  if (!valid_name(name))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "scheduler name '" + name + "' must be letters, digits, '-', '_' or '.'");
  if (traits.help.find('\n') != std::string_view::npos)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "scheduler " + name + ": the help must be one line");
  if (!traits.make)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "scheduler " + name + " has no implementation");
  Registry& r = registry();
  const std::unique_lock lock(r.mutex);
  bool taken = false;
  for (const SchedulerTraits& t : builtin()) taken = taken || t.name == name;
  for (const Registered& row : r.rows) taken = taken || row.name == name;
  if (taken)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "a scheduler named '" + name + "' exists already");
  Registered& row = r.rows.emplace_back(Registered{name, std::string(traits.help), traits});
  row.traits.name = row.name;
  row.traits.help = row.help;
  // It cannot hold where planning waits for the robot or runs first, or where
  // the prediction is Sched-2's expected tour (scheduler.hpp).
  row.traits.departs_at_later_of_two = traits.departs_at_later_of_two &&
                                       !traits.departs_after_arrival &&
                                       !traits.plans_everything_first && !traits.needs_tour_profile;
  row.traits.id =
      static_cast<SchedulerId>(kFirstRegisteredId + static_cast<int>(r.rows.size()) - 1);
  return row.traits.id;
}

Schedule make_schedule(std::string_view scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour,
                       const PathProfile* given_order, std::span<const PathProfile> leg_profiles) {
  const SchedulerTraits* t = find_scheduler(scheduler);
  if (t == nullptr)
    throw SchedulingError(
        SchedulingError::Code::unknown_scheduler,
        "unknown scheduler '" + std::string(scheduler) + "' (known: " + scheduler_list() + ")");
  return make_schedule(*t, profile, legs, tour, given_order, leg_profiles);
}

Schedule make_schedule(const SchedulerTraits& scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour,
                       const PathProfile* given_order, std::span<const PathProfile> leg_profiles) {
  const SchedulerTraits* t = &scheduler;
  if (t->needs_tour_profile && !tour)
    throw SchedulingError(
        SchedulingError::Code::needs_tour_profile,
        "scheduler " + std::string(t->name) + " needs a tour profile (tour_profile)");
  if (!leg_profiles.empty() && leg_profiles.size() != legs.size())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "make_schedule: one profile per leg, or none");
  Schedule schedule = !leg_profiles.empty() && t->make_per_leg ? t->make_per_leg(leg_profiles, legs)
                      : given_order != nullptr && t->make_with_given_order
                          ? t->make_with_given_order(profile, *given_order, legs, tour)
                          : t->make(profile, legs, tour);
  schedule.scheduler = t->id;  // the row's, whatever the implementation says
  return schedule;
}

Schedule make_schedule(const SchedulerTraits& scheduler, const LengthProfiles& profiles,
                       const LengthProfiles& given_order, std::span<const double> legs,
                       const std::optional<TourProfile>& tour) {
  if (!scheduler.make_by_length)
    throw SchedulingError(
        SchedulingError::Code::bad_argument,
        "scheduler " + std::string(scheduler.name) + " takes no profiles by leg length");
  if (scheduler.needs_tour_profile && !tour)
    throw SchedulingError(
        SchedulingError::Code::needs_tour_profile,
        "scheduler " + std::string(scheduler.name) + " needs a tour profile (tour_profile)");
  const bool valid = !profiles.profiles.empty() && !given_order.profiles.empty() &&
                     profiles.classes() == profiles.bounds.size() + 1 &&
                     given_order.classes() == given_order.bounds.size() + 1;
  if (!valid)
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "make_schedule: one profile per class of leg length");
  Schedule schedule = scheduler.make_by_length(profiles, given_order, legs, tour);
  schedule.scheduler = scheduler.id;
  return schedule;
}

}  // namespace courier::scheduling
