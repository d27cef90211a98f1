courier_test(number_table_test courier::scenario)
