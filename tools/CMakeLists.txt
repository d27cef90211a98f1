# The command line sits above everything.
add_library(courier_cli
  app.cpp
  yaml_reader.cpp
  json_output.cpp
  scenario.cpp
  run_command.cpp
  path_command.cpp
  world_source.cpp
  tsplib.cpp)
add_library(courier::cli ALIAS courier_cli)
target_include_directories(courier_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_cli PUBLIC courier::world courier::kernel
  courier::planners courier::scheduling yaml-cpp nlohmann_json::nlohmann_json
  CLI11::CLI11 spdlog::spdlog fmt::fmt)
courier_warnings(courier_cli)

add_executable(courier main.cpp)
target_link_libraries(courier PRIVATE courier::cli)
courier_warnings(courier)
# The binary lives at the top of the build tree: build/release/courier.
set_target_properties(courier PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
