# doctest unit, property and scenario tests, one executable per file, each
# registered with CTest.
add_library(courier_doctest_main STATIC doctest_main.cpp)
target_link_libraries(courier_doctest_main PUBLIC doctest::doctest)

# Hermetic: every test has a cache folder of its own (COURIER_CACHE_DIR, the
# `profile: auto` calibrations of tools/experiments/auto_profile.hpp) under
# the build tree, and the fixture fresh_test_caches, which CTest runs before
# any test that requires it, empties them all: no test reads what an earlier
# run, another test or the user's ~/.cache/courier holds. Every add_test is
# followed by courier_hermetic(NAME); hermetic_test checks that none is not.
set(COURIER_TEST_CACHES ${PROJECT_BINARY_DIR}/test-caches)
add_test(NAME fresh_test_caches COMMAND ${CMAKE_COMMAND} -E rm -rf ${COURIER_TEST_CACHES})
set_tests_properties(fresh_test_caches PROPERTIES FIXTURES_SETUP courier_test_caches)
function(courier_hermetic name)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED courier_test_caches
    ENVIRONMENT_MODIFICATION "COURIER_CACHE_DIR=set:${COURIER_TEST_CACHES}/${name}")
endfunction()
# An optional test whose tool this build lacks: registered all the same, it
# says why and exits 77, skipped, or fails under COURIER_REQUIRE_ALL=1.
function(courier_skipped_test name reason)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/skip_test.sh ${name} "${reason}")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  courier_hermetic(${name})
endfunction()

function(courier_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} courier_doctest_main)
  target_compile_definitions(${name} PRIVATE
    COURIER_DATA_DIR="${COURIER_DATA_DIR}"
    COURIER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COURIER_BINARY="$<TARGET_FILE:courier>")
  courier_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  courier_hermetic(${name})
endfunction()

add_test(NAME data_checksums COMMAND sha256sum -c --quiet SHA256SUMS WORKING_DIRECTORY ${COURIER_DATA_DIR})
courier_hermetic(data_checksums)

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
courier_hermetic(layering_test)
add_test(NAME layering_self_test COMMAND Python3::Interpreter
  ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
courier_hermetic(layering_self_test)

# docs/results.md is generated from docs/results (tools/readme-results), never
# typed: it must match the summaries tools/reproduce-results wrote.
add_test(NAME readme_results_test COMMAND Python3::Interpreter
  ${PROJECT_SOURCE_DIR}/tools/readme-results --check ${PROJECT_SOURCE_DIR})
courier_hermetic(readme_results_test)

# Every test above is hermetic (its own fresh cache folder), as CTest itself
# lists them; the checker's self-test shows it fails on a test that is not.
add_test(NAME hermetic_test COMMAND Python3::Interpreter
  ${CMAKE_CURRENT_SOURCE_DIR}/hermetic/check_hermetic.py ${CMAKE_CTEST_COMMAND}
  ${PROJECT_BINARY_DIR} ${COURIER_TEST_CACHES})
courier_hermetic(hermetic_test)
