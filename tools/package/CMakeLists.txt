# Installation: `cmake --install BUILD --prefix P` installs the libraries,
# their headers (P/include/courier/...), the courier binary and a CMake
# package, so that another project can write
#
#   find_package(courier REQUIRED)
#   target_link_libraries(mine PRIVATE courier::sim)   # or courier::runs, courier::cli, ...
#
# One exported target per layer (README.md, "Architecture"): courier::scheduling,
# courier::planners, courier::kernel, courier::world, courier::execution (and
# courier::sim, all three), courier::io, courier::scenario, courier::runs,
# courier::experiments, courier::cli. tests/package builds such a project
# against a temporary prefix.
include(CMakePackageConfigHelpers)

add_library(courier_sim INTERFACE)
add_library(courier::sim ALIAS courier_sim)
target_link_libraries(courier_sim INTERFACE courier_kernel courier_world courier_execution)

set(courier_layers scheduling planners kernel world execution sim io scenario runs experiments
    cli)
set(courier_exported)
foreach(layer IN LISTS courier_layers)
  # Headers are included by their path from the repository root
  # ("sim/grid.hpp"); installed, that root is include/courier.
  set_target_properties(courier_${layer} PROPERTIES
    EXPORT_NAME ${layer}
    INTERFACE_INCLUDE_DIRECTORIES
      "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/courier>")
  list(APPEND courier_exported courier_${layer})
endforeach()

install(TARGETS ${courier_exported} EXPORT courier-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/courier)
install(TARGETS courier RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The public headers of every layer, in the tree's own layout.
foreach(folder scheduling planners sim)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/courier
    FILES_MATCHING PATTERN "*.hpp")
endforeach()
foreach(folder io scenario runs experiments cli)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/${folder}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/courier/tools FILES_MATCHING PATTERN "*.hpp")
endforeach()

set(courier_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/courier)
install(EXPORT courier-targets NAMESPACE courier:: DESTINATION ${courier_cmake_dir})
configure_package_config_file(courier-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/courier-config.cmake INSTALL_DESTINATION ${courier_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/courier-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/courier-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/courier-config-version.cmake DESTINATION ${courier_cmake_dir})
