courier_test(cli_test courier::cli)
courier_test(regression_test courier::cli)
courier_test(step_test courier::cli)
courier_test(error_test courier::cli)
# gdb stops at --break-at-event and the pretty-printers show that event's
# state: in every build with debug info (Release too, by COURIER_DEBUG_INFO),
# where gdb is installed; elsewhere it is registered as a skip saying why.
find_program(COURIER_GDB gdb)
if(NOT COURIER_GDB)
  courier_skipped_test(gdb_test "gdb not found (apt-get install gdb; tools/setup installs it)")
elseif(NOT (CMAKE_BUILD_TYPE MATCHES "^(Debug|RelWithDebInfo)$" OR
            (CMAKE_BUILD_TYPE STREQUAL "Release" AND COURIER_DEBUG_INFO)))
  courier_skipped_test(gdb_test "the ${CMAKE_BUILD_TYPE} build has no debug info (COURIER_DEBUG_INFO)")
else()
  add_test(NAME gdb_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_test.sh ${COURIER_GDB}
    $<TARGET_FILE:courier> ${PROJECT_SOURCE_DIR})
  set_tests_properties(gdb_test PROPERTIES TIMEOUT 300)
  courier_hermetic(gdb_test)
endif()
courier_test(batch_test courier::cli)
courier_test(compare_test courier::cli)
courier_test(fingerprint_test courier::cli)
courier_test(replay_test courier::cli)
courier_test(resolved_test courier::cli)
# The JSON Schemas in docs/schemas against what run --json and --trace print
# (Python's jsonschema: Debian's python3-jsonschema), and the replay and
# comparison pages in Debian's headless Chromium (status 77, skipped, when it
# is not installed, a failure under COURIER_REQUIRE_ALL=1; tools/setup installs it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME schema_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.py
  $<TARGET_FILE:courier> ${PROJECT_SOURCE_DIR})
courier_hermetic(schema_test)
add_test(NAME viewer_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py
  $<TARGET_FILE:courier> ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
courier_hermetic(viewer_test)

# The stepper on a terminal (a pseudo-terminal): prompt, history, Enter repeats.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME step_tty_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/step_tty_test.py
  $<TARGET_FILE:courier> ${PROJECT_SOURCE_DIR}/scenarios/default.yaml)
set_tests_properties(step_tty_test PROPERTIES TIMEOUT 120)
courier_hermetic(step_tty_test)
# Held-out statistics and pins (its first case, 400 trials under 11
# schedulers, is skipped under the sanitizers: COURIER_SANITIZED=1).
courier_test(held_out_test courier::cli)
