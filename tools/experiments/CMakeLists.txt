# Many runs: deterministic batches (threads, shards, journals), estimates
# with intervals, calibration, comparison, gnuplot figures.
add_library(courier_experiments
  batch.cpp
  estimate.cpp
  plot.cpp
  calibration.cpp
  comparison.cpp)
add_library(courier::experiments ALIAS courier_experiments)
target_include_directories(courier_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_experiments PUBLIC courier::runs Threads::Threads)
courier_warnings(courier_experiments)
