courier_test(cli_test courier::cli)
courier_test(regression_test courier::cli)
courier_test(step_test courier::cli)
courier_test(error_test courier::cli)
# gdb stops at --break-at-event and the pretty-printers show that event's
# state: only in builds with debug info, and only where gdb is installed.
find_program(COURIER_GDB gdb)
if(COURIER_GDB AND CMAKE_BUILD_TYPE MATCHES "^(Debug|RelWithDebInfo)$")
  add_test(NAME gdb_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_test.sh ${COURIER_GDB}
    $<TARGET_FILE:courier> ${PROJECT_SOURCE_DIR})
  set_tests_properties(gdb_test PROPERTIES TIMEOUT 300)
endif()
courier_test(batch_test courier::cli)
courier_test(compare_test courier::cli)
