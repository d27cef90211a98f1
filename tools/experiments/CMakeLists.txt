# Many runs: deterministic batches (threads, shards, journals), estimates
# with intervals, calibration, comparison, gnuplot figures, the comparison page.
set(comparison_page ${CMAKE_CURRENT_SOURCE_DIR}/comparison_page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${comparison_page})
file(READ ${comparison_page} COURIER_COMPARISON_PAGE)
configure_file(comparison_page_text.cpp.in comparison_page_text.cpp @ONLY)

add_library(courier_experiments
  batch.cpp
  estimate.cpp
  plot.cpp
  calibration.cpp
  profile_calibration.cpp
  auto_profile.cpp
  opened_scenario.cpp
  trial_record.cpp
  comparison.cpp
  comparison_sweep.cpp
  comparison_page.cpp
  comparison_plots.cpp
  comparison_breakdown.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/comparison_page_text.cpp)
add_library(courier::experiments ALIAS courier_experiments)
target_include_directories(courier_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_experiments PUBLIC courier::runs Threads::Threads)
courier_warnings(courier_experiments)
