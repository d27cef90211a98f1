courier_test(auto_profile_test courier::experiments)
