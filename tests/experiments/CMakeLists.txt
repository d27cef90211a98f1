courier_test(auto_profile_test courier::experiments)
courier_test(class_profiles_test courier::experiments)
courier_test(opened_scenario_test courier::experiments)
