# Worked examples of the extension points (README.md, "Where to add things"):
# a scheduler registered with its traits, an anytime path planner plugged in
# through the anytime concept, a profile from a function or a file; and
# courier-examples, the command line with them registered. They sit above
# the CLI, like a user's own project (tests/package builds one out of tree).
add_library(courier_examples
  user_scheduler.cpp
  weighted_astar.cpp
  user_profile.cpp
  register_examples.cpp)
target_include_directories(courier_examples PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_examples PUBLIC courier::runs)
courier_warnings(courier_examples)

add_executable(courier-examples main.cpp)
target_link_libraries(courier-examples PRIVATE courier_examples courier::cli)
courier_warnings(courier-examples)
set_target_properties(courier-examples PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
