# The extension points (README.md, "Where to add things") and their worked
# examples in tools/examples: a registered scheduler, a plugged-in anytime
# path planner, a profile from a function or a file.
courier_test(scheduler_registry_test courier::scheduling Threads::Threads)
courier_test(user_scheduler_test courier_examples courier::cli)
courier_test(path_planner_test courier_examples courier::cli)
courier_test(user_profile_test courier_examples courier::cli)
