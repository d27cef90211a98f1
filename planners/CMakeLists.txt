# Anytime algorithms, generic over a small environment interface (A*) or a
# distance function (tours). Includes nothing of ours.
add_library(courier_planners
  two_opt.cpp
  or_opt.cpp
  held_karp.cpp)
add_library(courier::planners ALIAS courier_planners)
target_include_directories(courier_planners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_planners PUBLIC Boost::headers)
courier_warnings(courier_planners)
