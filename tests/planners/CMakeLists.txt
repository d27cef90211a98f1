courier_test(astar_test courier::scenario courier::planners Boost::graph)
courier_test(tour_test courier::planners courier::scenario)
courier_test(anytime_contract_test courier::world courier::planners)
courier_test(spanning_tree_test courier::planners Boost::graph)
