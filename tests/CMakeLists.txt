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
add_subdirectory(cli)
add_subdirectory(fuzz)
