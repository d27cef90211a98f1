// TimelineBuilder: turns deliberation decisions into a Schedule.
//
// The processor works as early as possible, legs in order; a leg begins when
// the robot has arrived and the leg's path planning is done
// (B_i = max(E_{i-1}, end of its planning)). Building every schedule this way
// makes feasibility hold by construction, whatever rounding the optimiser
// did: the timeline is recomputed from the decisions, never copied from them.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "scheduling/departure.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling::detail {

// delta split over the profile's segments, steepest first.
std::vector<double> split_by_segment(const PathProfile& profile, double distance, double delta);

// Throws std::invalid_argument unless legs is non-empty, finite and >= 0.
void validate_legs(std::span<const double> legs);

// The timeline's clock: when the processor and the robot are next free. A
// leg's planning is the processor's next slice, and the leg departs at the
// later of the robot's arrival and that slice's end (departure.hpp). The
// builder below places every scheduler's legs by it; the prediction interval
// replays each of its draws by it, without recording the legs
// (tools/runs/prediction_interval.cpp).
struct TimelineClock {
  double processor = 0;
  double robot = 0;
  // Places a leg planned for `deliberation` seconds that takes `travel`:
  // returns its begin; the robot is then free at its end.
  double place(double deliberation, double travel) {
    if (deliberation > 0) processor += deliberation;
    const double begin = departure(robot, processor);
    robot = begin + travel;
    return begin;
  }
  // The processor idles until the robot has arrived (the greedy baseline).
  void processor_waits_for_robot() { processor = std::max(processor, robot); }
  // The robot stays where it is until time t (the plan-first baseline).
  void robot_waits_until(double t) { robot = std::max(robot, t); }
};

class TimelineBuilder {
 public:
  TimelineBuilder(const PathProfile& profile, SchedulerId scheduler, std::size_t legs = 0)
      : profile_(&profile) {
    schedule_.scheduler = scheduler;
    schedule_.legs.reserve(legs);
    schedule_.processor.reserve(legs + 1);
  }
  // Legs added from now on follow `profile` (Pr-III: its prefix keeps the
  // given order, the improved tour's legs have their own profile). It must
  // outlive the builder.
  void use_profile(const PathProfile& profile) { profile_ = &profile; }
  // The schedule continues a run: the processor is free from `processor`,
  // the robot from `robot` (closed-loop rescheduling, scheduling/run_state.hpp).
  void resume_at(double processor, double robot) { clock_ = {processor, robot}; }
  double processor_time() const { return clock_.processor; }
  double robot_time() const { return clock_.robot; }
  void processor_waits_for_robot() { clock_.processor_waits_for_robot(); }
  void robot_waits_until(double t) { clock_.robot_waits_until(t); }
  void add_tour_improvement(double seconds);
  void add_leg(double distance, double deliberation, bool expected = false);
  // A leg planned until complete (LegPlan::until_complete).
  void add_complete_leg(double distance);
  Schedule finish(std::size_t prefix = 0);

 private:
  // Its deliberation as the processor's next slice, then the travel.
  void place(LegPlan leg, double travel);

  const PathProfile* profile_;
  Schedule schedule_;
  TimelineClock clock_;
};

}  // namespace courier::scheduling::detail
