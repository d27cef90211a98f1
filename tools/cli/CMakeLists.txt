# The command line: one file per subcommand, the app that maps errors to exit
# statuses, the stepper. Sits above everything.
add_library(courier_cli
  app.cpp
  batch_flags.cpp
  plan_command.cpp
  run_command.cpp
  step_command.cpp
  path_command.cpp
  tour_command.cpp
  calibrate_command.cpp
  compare_command.cpp
  view_command.cpp
  world_command.cpp
  schedulers_command.cpp)
add_library(courier::cli ALIAS courier_cli)
target_include_directories(courier_cli PUBLIC ${PROJECT_SOURCE_DIR})
# libedit (BSD licence): the stepper's line editing and history on a terminal.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
target_link_libraries(courier_cli PUBLIC courier::experiments CLI11::CLI11 spdlog::spdlog
  PRIVATE PkgConfig::LIBEDIT)
courier_warnings(courier_cli)

add_executable(courier main.cpp)
target_link_libraries(courier PRIVATE courier::cli)
courier_warnings(courier)
# The binary lives at the top of the build tree: build/release/courier.
set_target_properties(courier PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
