# Google Benchmark suite, run by tools/bench. One executable per area.
function(courier_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main)
  courier_warnings(${name})
endfunction()

courier_bench(kernel_bench courier::kernel)
courier_bench(astar_bench courier::world courier::planners Boost::graph)
courier_bench(tour_bench courier::planners)
courier_bench(schedule_bench courier::scheduling)
courier_bench(landmark_bench courier::world)
target_compile_definitions(
  landmark_bench PRIVATE COURIER_MAZE_MAP="${PROJECT_SOURCE_DIR}/tests/data/movingai/maze/maze512-32-9.map")
