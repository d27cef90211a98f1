# libFuzzer targets for the loaders of user files (COURIER_FUZZ=ON; run them
# with tools/fuzz). libFuzzer ships with clang only. Our own libraries get
# coverage instrumentation and ASan/UBSan here, so a plain
# `cmake -DCOURIER_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++` build fuzzes well;
# third-party libraries (yaml-cpp) are used as installed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COURIER_FUZZ=ON needs clang (libFuzzer), but CMAKE_CXX_COMPILER is "
    "${CMAKE_CXX_COMPILER} (${CMAKE_CXX_COMPILER_ID}); configure a separate build dir with "
    "-DCMAKE_CXX_COMPILER=clang++, e.g. via tools/fuzz")
endif()

set(courier_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=all)
foreach(lib courier_world courier_scheduling courier_planners courier_io courier_scenario)
  target_compile_options(${lib} PRIVATE ${courier_fuzz_flags})
endforeach()

# The loaders' layer alone (tools/scenario), not the CLI: the fuzzers need
# nothing else.
add_library(courier_fuzz_entries STATIC entries.cpp)
target_include_directories(courier_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_fuzz_entries PUBLIC courier::scenario)
target_compile_options(courier_fuzz_entries PRIVATE ${courier_fuzz_flags})
courier_warnings(courier_fuzz_entries)

foreach(target scenario profile map)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE courier_fuzz_entries)
  target_compile_options(${target}_fuzzer PRIVATE ${courier_fuzz_flags})
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  courier_warnings(${target}_fuzzer)
endforeach()
