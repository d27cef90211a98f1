# The discrete-event kernel: knows nothing of planners or schedulers.
add_library(courier_kernel
  simulation.cpp)
add_library(courier::kernel ALIAS courier_kernel)
target_include_directories(courier_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_kernel PUBLIC Boost::headers)
courier_warnings(courier_kernel)

# The gridworld: cells, random standard worlds, Moving AI map files, ASCII
# rendering, BFS distances, landmark distances, the grid as an A* environment,
# the path planners (A*, ALT and registered ones, path_planner.hpp), and the
# obstacle-avoidance fallback navigator.
add_library(courier_world
  grid.cpp
  world_generator.cpp
  map_file.cpp
  ascii_render.cpp
  bfs.cpp
  landmarks.cpp
  navigator.cpp
  path_planner.cpp
  alt_planner.cpp)
add_library(courier::world ALIAS courier_world)
target_include_directories(courier_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_world PUBLIC courier::planners)
courier_warnings(courier_world)

# Execution: a deliberation schedule replayed in the kernel, on the world,
# with the anytime planners; deliberation_plan.hpp adapts a scheduler's
# Schedule to it (sim/ may use scheduling/, never the reverse).
add_library(courier_execution
  execution.cpp
  improved_tour.cpp
  robot_motion.cpp
  leg_record.cpp
  trace_event.cpp
  deliberation_plan.cpp
  closed_loop.cpp)
add_library(courier::execution ALIAS courier_execution)
target_include_directories(courier_execution PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_execution PUBLIC courier::kernel courier::world courier::planners
  courier::scheduling)
courier_warnings(courier_execution)
