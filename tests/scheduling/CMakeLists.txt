# GLPK is the independent reference for Sched-1's LP and Pr-III's split (tests only).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

courier_test(profile_test courier::scheduling)
courier_test(sched1_test courier::scheduling ${GLPK_LIBRARY})
target_include_directories(sched1_test SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
courier_test(sched2_test courier::scheduling)
courier_test(pr3_test courier::scheduling ${GLPK_LIBRARY})
target_include_directories(pr3_test SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
courier_test(scheduler_test courier::scheduling)
courier_test(run_state_test courier::scheduling)
courier_test(lower_hull_test courier::scheduling)
courier_test(leg_spread_test courier::scheduling)
