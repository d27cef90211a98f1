courier_test(prediction_interval_test courier::runs)
