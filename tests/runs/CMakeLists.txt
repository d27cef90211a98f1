courier_test(prediction_interval_test courier::runs)
courier_test(tour_model_test courier::runs)
