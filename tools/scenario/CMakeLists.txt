# What a user writes: scenarios, profile files, the default profile compiled
# in, TSPLIB instances, Moving AI files; all read through tools/io.
set(default_profile ${PROJECT_SOURCE_DIR}/scenarios/profiles/standard.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_profile})
file(READ ${default_profile} COURIER_DEFAULT_PROFILE)
configure_file(default_profile_text.cpp.in default_profile_text.cpp @ONLY)

add_library(courier_scenario
  yaml_reader.cpp
  scenario.cpp
  tour_distance.cpp
  profile_used.cpp
  profile_yaml.cpp
  default_profile.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_profile_text.cpp
  map_files.cpp
  scen_file.cpp
  number_table.cpp
  tsplib.cpp
  world_source.cpp
  scenario_metric.cpp)
add_library(courier::scenario ALIAS courier_scenario)
target_include_directories(courier_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_scenario PUBLIC courier::io courier::world courier::planners
  courier::scheduling yaml-cpp)
courier_warnings(courier_scenario)
