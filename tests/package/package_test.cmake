# package_test: install the build tree into a fresh prefix, build the project
# in consumer/ against it with find_package(courier), and check that the
# consumer, which calls the installed libraries (the scheduling layer and
# the whole command line), prints what the installed courier binary prints,
# byte for byte. Run by CTest (tests/package/CMakeLists.txt) as
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=... -DGENERATOR=...
#         -DSANITIZE=ON|OFF -P package_test.cmake
cmake_minimum_required(VERSION 3.25)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
  set(errors "${err}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file bin/courier include/courier/sim/execution.hpp include/courier/tools/cli/app.hpp
    include/courier/planners/detail/open_list.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
file(GLOB config ${prefix}/lib*/cmake/courier/courier-config.cmake)
if(NOT config)
  message(FATAL_ERROR "no courier-config.cmake under ${prefix}/lib*/cmake/courier")
endif()
# The package stands alone: nothing installed points back into the source or build tree.
file(GLOB package_files ${prefix}/lib*/cmake/courier/*.cmake)
foreach(file IN LISTS package_files)
  file(READ ${file} text)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} refers to ${tree}")
    endif()
  endforeach()
endforeach()

set(flags)
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
      -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${build}
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_PREFIX_PATH=${prefix} ${flags})
run("building the consumer" ${CMAKE_COMMAND} --build ${build})

# The same bytes from the consumer and from the installed binary.
set(abstract ${SOURCE_DIR}/scenarios/examples/abstract.yaml)
set(grid ${SOURCE_DIR}/scenarios/examples/corridor.yaml)
foreach(arguments "plan;${abstract};--json" "run;${grid};--json")
  run("consumer ${arguments}" ${build}/consumer ${arguments})
  set(mine "${output}")
  if(NOT errors MATCHES "sched1 predicts 26")
    message(FATAL_ERROR "the consumer's Sched-1 did not predict 26: ${errors}")
  endif()
  run("courier ${arguments}" ${prefix}/bin/courier ${arguments})
  if(NOT mine STREQUAL output)
    message(FATAL_ERROR "consumer ${arguments} printed\n${mine}\nbut courier printed\n${output}")
  endif()
endforeach()
if(NOT mine MATCHES "\"simulated_completion\":")
  message(FATAL_ERROR "no simulated_completion in: ${mine}")
endif()

# Bad input: the library's errors keep the CLI's exit status and one line.
execute_process(COMMAND ${build}/consumer plan ${WORK_DIR}/missing.yaml
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "missing.yaml")
  message(FATAL_ERROR "a missing file gave status ${status}: ${err}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "package_test: installed, built the consumer against it, outputs equal")
