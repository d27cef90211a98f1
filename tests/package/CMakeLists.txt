# The installed package (tools/package) used by a project outside the tree:
# install into a fresh prefix, build consumer/ with find_package(courier).
add_test(NAME package_test COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -DCXX=${CMAKE_CXX_COMPILER}
  -DGENERATOR=${CMAKE_GENERATOR} -DSANITIZE=${COURIER_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package_test PROPERTIES TIMEOUT 600)
courier_hermetic(package_test)
