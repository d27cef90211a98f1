courier_test(prediction_interval_test courier::runs)
courier_test(tour_model_test courier::runs)
courier_test(closed_loop_execution_test courier::runs)
courier_test(record_fields_test courier::experiments)
