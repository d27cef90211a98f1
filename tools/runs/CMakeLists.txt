# One run: a scenario becomes a schedule (planning.hpp) and an execution
# replaying it (prepared_run.hpp), and its report (JSON, summary, trace
# records, the replay page).
set(replay_page ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${replay_page})
file(READ ${replay_page} COURIER_REPLAY_PAGE)
configure_file(replay_page_text.cpp.in replay_page_text.cpp @ONLY)

add_library(courier_runs
  planning.cpp
  resolved_scenario.cpp
  prepared_run.cpp
  prediction_interval.cpp
  closed_loop_forecast.cpp
  trace_record.cpp
  leg_table.cpp
  replay_page.cpp
  user_rescheduler.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_page_text.cpp
  debug_break.cpp)
add_library(courier::runs ALIAS courier_runs)
target_include_directories(courier_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_runs PUBLIC courier::scenario courier::execution fmt::fmt)
courier_warnings(courier_runs)
