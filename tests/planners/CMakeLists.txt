courier_test(astar_test courier::world courier::planners Boost::graph)
courier_test(tour_test courier::planners courier::cli)
