courier_test(profile_test courier::scheduling)
courier_test(sched1_test courier::scheduling)
courier_test(sched2_test courier::scheduling)
courier_test(pr3_test courier::scheduling)
