# courier_soak: the soak test (tools/soak/run builds and runs it; tools/test, 200 scenarios).
find_package(Threads REQUIRED)
add_executable(courier_soak soak.cpp)
target_link_libraries(courier_soak PRIVATE courier::experiments Threads::Threads)
courier_warnings(courier_soak)
set_target_properties(courier_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
