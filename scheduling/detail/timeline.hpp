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

#include "scheduling/path_profile.hpp"
#include "scheduling/schedule.hpp"

namespace courier::scheduling::detail {

// delta split over the profile's segments, steepest first.
std::vector<double> split_by_segment(const PathProfile& profile, double distance, double delta);

// Throws std::invalid_argument unless legs is non-empty, finite and >= 0.
void validate_legs(std::span<const double> legs);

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
  void resume_at(double processor, double robot) { processor_ = processor, robot_ = robot; }
  // A new schedule from `processor` and `robot`, keeping the memory: the
  // prediction interval replays each of its draws through one builder.
  void restart(double processor, double robot);
  double processor_time() const { return processor_; }
  double robot_time() const { return robot_; }
  // The processor idles until the robot has arrived (the greedy baseline).
  void processor_waits_for_robot();
  // The robot stays where it is until time t (the plan-first baseline).
  void robot_waits_until(double t) { robot_ = std::max(robot_, t); }
  void add_tour_improvement(double seconds);
  void add_leg(double distance, double deliberation, bool expected = false);
  // A leg planned until complete (LegPlan::until_complete).
  void add_complete_leg(double distance);
  // A leg whose planning and travel are known (one draw of the interval):
  // `deliberation` seconds as the processor's next slice, then `travel`.
  void add_measured_leg(double distance, double deliberation, double travel);
  // The legs placed so far.
  const std::vector<LegPlan>& legs() const { return schedule_.legs; }
  Schedule finish(std::size_t prefix = 0);

 private:
  // Its deliberation as the processor's next slice, then the travel.
  void place(LegPlan leg, double travel);

  const PathProfile* profile_;
  Schedule schedule_;
  double processor_ = 0;
  double robot_ = 0;
};

}  // namespace courier::scheduling::detail
