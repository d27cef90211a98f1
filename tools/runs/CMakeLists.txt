# One run: a scenario becomes a schedule (planning.hpp) and an execution
# replaying it (prepared_run.hpp), and its report (JSON, summary).
add_library(courier_runs
  planning.cpp
  prepared_run.cpp
  debug_break.cpp)
add_library(courier::runs ALIAS courier_runs)
target_include_directories(courier_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_runs PUBLIC courier::scenario courier::execution fmt::fmt)
courier_warnings(courier_runs)
