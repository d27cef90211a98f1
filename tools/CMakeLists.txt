# The command line sits above everything.
set(default_profile ${PROJECT_SOURCE_DIR}/scenarios/profiles/standard.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_profile})
file(READ ${default_profile} COURIER_DEFAULT_PROFILE)
configure_file(default_profile_text.cpp.in default_profile_text.cpp @ONLY)

find_package(Threads REQUIRED)
add_library(courier_cli
  app.cpp
  yaml_reader.cpp
  json_output.cpp
  scenario.cpp
  profile_yaml.cpp
  default_profile.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_profile_text.cpp
  planning.cpp
  plan_command.cpp
  batch.cpp
  batch_flags.cpp
  estimate.cpp
  plot.cpp
  calibration.cpp
  calibrate_command.cpp
  comparison.cpp
  compare_command.cpp
  simulation_setup.cpp
  run_command.cpp
  step_command.cpp
  debug_break.cpp
  path_command.cpp
  tour_command.cpp
  world_source.cpp
  tsplib.cpp)
add_library(courier::cli ALIAS courier_cli)
target_include_directories(courier_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_cli PUBLIC courier::execution courier::world courier::kernel
  courier::planners courier::scheduling yaml-cpp nlohmann_json::nlohmann_json
  CLI11::CLI11 spdlog::spdlog fmt::fmt Threads::Threads)
courier_warnings(courier_cli)

add_executable(courier main.cpp)
target_link_libraries(courier PRIVATE courier::cli)
courier_warnings(courier)
# The binary lives at the top of the build tree: build/release/courier.
set_target_properties(courier PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(soak)
