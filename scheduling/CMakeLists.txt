# Pure computation: performance profiles in, deliberation schedules out.
# Includes nothing of ours.
add_library(courier_scheduling
  path_profile.cpp
  tour_profile.cpp
  detail/timeline.cpp
  sched1.cpp
  run_state.cpp
  sched2.cpp
  pr3.cpp
  baselines.cpp
  feasibility.cpp
  scheduler.cpp
  allotment.cpp
  sampled_profile.cpp
  lower_hull.cpp
  leg_spread.cpp
  search_outlook.cpp
  incomplete_profile.cpp
  expected_use.cpp
  closed_loop_model.cpp
  closed_loop_policy.cpp
  policy_replay.cpp)
add_library(courier::scheduling ALIAS courier_scheduling)
target_include_directories(courier_scheduling PUBLIC ${PROJECT_SOURCE_DIR})
courier_warnings(courier_scheduling)
