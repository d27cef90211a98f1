# doctest unit, property and scenario tests, one executable per file, each
# registered with CTest.
add_library(courier_doctest_main STATIC doctest_main.cpp)
target_link_libraries(courier_doctest_main PUBLIC doctest::doctest)

function(courier_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} courier_doctest_main)
  target_compile_definitions(${name} PRIVATE
    COURIER_DATA_DIR="${COURIER_DATA_DIR}"
    COURIER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COURIER_BINARY="$<TARGET_FILE:courier>")
  courier_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_test(NAME data_checksums COMMAND sha256sum -c --quiet SHA256SUMS WORKING_DIRECTORY ${COURIER_DATA_DIR})

add_subdirectory(sim)
add_subdirectory(planners)
add_subdirectory(scheduling)
add_subdirectory(scenario)
add_subdirectory(runs)
add_subdirectory(experiments)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(package)
add_subdirectory(extensions)
add_subdirectory(python)

# The layers (README.md, "Architecture"): every #include respects them,
# nothing refers to the sibling folder shared/, and every repository path a
# comment cites exists. The self-test checks that the checker fails on a tree
# with violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering_test COMMAND Python3::Interpreter
  ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test COMMAND Python3::Interpreter
  ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)

# docs/results.md is generated from docs/results (tools/readme-results), never
# typed: it must match the summaries tools/reproduce-results wrote.
add_test(NAME readme_results_test COMMAND Python3::Interpreter
  ${PROJECT_SOURCE_DIR}/tools/readme-results --check ${PROJECT_SOURCE_DIR})
