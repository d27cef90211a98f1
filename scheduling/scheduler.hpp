// The schedulers as data: one row per scheduler, with what the rest of the
// program needs to know about it. Every list of schedulers (help text,
// validation, compare, the soak, the stepper) reads this table, and code
// asks a row's traits instead of comparing names. Adding a scheduler means
// one row here and its implementation, or, from outside the sources,
// register_scheduler() below (tools/examples/user_scheduler.cpp).
//
//   none | plan-first | greedy    baselines (scheduling/baselines.hpp)
//   pr1                           Sched-1, optimal for a fixed tour
//   pr2                           Sched-2: improve the tour first (needs a tour profile)
//   pr3                           prefix planned, rest improved meanwhile (needs a tour profile)
//   pr1-cl | pr2-cl | pr3-cl      the same, closed loop: re-solved at every decision point
//   pr1-dp | pr1-voc              pr1-cl with the search monitored (DP or myopic stopping)
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scheduling/length_profiles.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"
#include "scheduling/scheduler_id.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {

// How a closed-loop scheduler decides whether the search under way goes on
// (sim/closed_loop.hpp): by the re-solved schedule's allotment, or at each
// monitoring point by a stopping rule on the search's dynamic profile.
enum class Monitor {
  none,   // the allotment Sched-1 gives it
  dp,     // Hansen and Zilberstein: optimal stopping by dynamic programming
  myopic  // value of computation: go on while the next increment is worth its cost
};

// Which calibrated path profile a scheduler plans with by default.
enum class ProfileVariant {
  given_order,    // legs in the order given (the random initial tour)
  improved_order  // legs in 2-opt's improved order (shorter, more detour per cell)
};

// `tour` is set whenever the row needs_tour_profile. May throw
// std::invalid_argument for legs or profiles it cannot schedule.
using ScheduleFunction =
    std::function<Schedule(const PathProfile& profile, std::span<const double> legs,
                           const std::optional<TourProfile>& tour)>;
// The same with the profile of legs in the given order as well.
using GivenOrderScheduleFunction =
    std::function<Schedule(const PathProfile& profile, const PathProfile& given_order,
                           std::span<const double> legs, const std::optional<TourProfile>& tour)>;

// The same given a profile per leg (conditioned on the leg's length).
using PerLegScheduleFunction = std::function<Schedule(std::span<const PathProfile> leg_profiles,
                                                      std::span<const double> legs)>;

// The same given a profile per class of leg length for each order
// (length_profiles.hpp): `profiles` for the row's own order, `given_order`
// for legs it keeps in the given order.
using LengthScheduleFunction =
    std::function<Schedule(const LengthProfiles& profiles, const LengthProfiles& given_order,
                           std::span<const double> legs, const std::optional<TourProfile>& tour)>;

struct SchedulerTraits {
  SchedulerId id;
  std::string_view name;  // the `scheduler:` key and --scheduler value
  std::string_view help;  // one line
  // Baselines are the schedulers compare pairs everything else against.
  bool baseline = false;
  // Plans every path to completion, whatever the profile's cap.
  bool plans_until_complete = false;
  // A leg's deliberation starts only once the robot stands at its start.
  bool departs_after_arrival = false;
  // The robot stays at l_0 until every path is planned.
  bool plans_everything_first = false;
  // Improves the tour first; needs a tour profile.
  bool needs_tour_profile = false;
  // A leg departs at the later of two uncertain times, the robot's arrival
  // and the end of its plan (made while the robot drives), so the
  // prediction adds the waits the schedule's timeline leaves out
  // (E[max] > max of expectations; tools/runs/planning.hpp). False for rows
  // that wait for planning alone (greedy, plan-first) and for those whose
  // up-front prediction is Sched-2's expected tour (pr2, pr3 and their
  // closed loops).
  bool departs_at_later_of_two = true;
  ProfileVariant profile = ProfileVariant::given_order;
  ScheduleFunction make = nullptr;
  // Plans the legs it keeps in the given order (Pr-III's prefix) with the
  // given-order profile, the rest with `profile`'s variant: make_schedule
  // calls this instead of `make` when it is given both profiles.
  GivenOrderScheduleFunction make_with_given_order = nullptr;
  // Closed loop: the schedule is the first decision; the execution solves
  // Pr-I again at every arrival and every end of a planning slice
  // (sim/closed_loop.hpp). Set to its open-loop twin (same `make`), which
  // compare pairs it with.
  std::optional<SchedulerId> closed_loop_of = std::nullopt;
  bool closed_loop() const { return closed_loop_of.has_value(); }
  // Closed loop only: how the search under way is monitored.
  Monitor monitor = Monitor::none;
  // Plans the given legs with a profile each, when make_schedule is given
  // them (Sched-1 stays exact with heterogeneous profiles); rows without it
  // plan every leg with `profile`.
  PerLegScheduleFunction make_per_leg = nullptr;
  // Plans with a profile per class of leg length, when make_schedule is
  // given them: pr2-cl and pr3-cl, whose expected improved tour's legs are
  // priced by the planning their class is expected to use, as the loop
  // prices them (tools/runs/planning.hpp).
  LengthScheduleFunction make_by_length = nullptr;
};

// Every scheduler: the built-in rows in the order above, then the registered
// ones in the order they were registered (a copy: the table may grow).
std::vector<SchedulerTraits> schedulers();
// The row named `name`, or null. Rows never move or change once added.
const SchedulerTraits* find_scheduler(std::string_view name);
// Adds a row (its name and help are copied; its id is assigned and
// returned), so that a scheduler written outside the sources is known to
// every list: help, validation, scenarios, run, plan, compare. Thread-safe.
// Throws std::invalid_argument for a taken name, a name that is empty or
// holds anything but letters, digits, '-', '_' and '.' (compare's
// --schedulers splits at ',' and reads ":paper"), a help of more than one
// line, or no `make`. departs_at_later_of_two is cleared for a row that
// departs after arrival, plans everything first or needs a tour profile.
SchedulerId register_scheduler(const SchedulerTraits& traits);
const SchedulerTraits& traits(SchedulerId id);
// "none, plan-first, ..." for messages and help.
std::string scheduler_list();

// Throws std::invalid_argument for an unknown name (listing the known ones),
// a missing tour profile, bad legs or an uncalibrated lambda. `given_order`:
// the profile of legs in the given order, for rows that plan some legs with
// it (make_with_given_order); null: `profile` for every leg. `leg_profiles`:
// a profile per given leg, for rows that take them (make_per_leg); empty:
// `profile` for every leg.
Schedule make_schedule(std::string_view scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour,
                       const PathProfile* given_order = nullptr,
                       std::span<const PathProfile> leg_profiles = {});
// The same for a row already found (what a resolved scenario holds): no
// lookup by name.
Schedule make_schedule(const SchedulerTraits& scheduler, const PathProfile& profile,
                       std::span<const double> legs, const std::optional<TourProfile>& tour,
                       const PathProfile* given_order = nullptr,
                       std::span<const PathProfile> leg_profiles = {});

// The same with a profile per class of leg length for each order, for a
// row that has make_by_length (std::invalid_argument otherwise).
Schedule make_schedule(const SchedulerTraits& scheduler, const LengthProfiles& profiles,
                       const LengthProfiles& given_order, std::span<const double> legs,
                       const std::optional<TourProfile>& tour);

}  // namespace courier::scheduling
