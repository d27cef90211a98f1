cmake_minimum_required(VERSION 3.25)
project(courier VERSION 0.1 LANGUAGES CXX)

# courier: a simulator of Boddy & Dean's robot courier. See README.md and
# the model (docs/model.md). Dependencies run one way:
#   scheduling, planners  <-  sim (kernel, world, execution)  <-  tools (CLI)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COURIER_WERROR "Treat warnings as errors" ON)
option(COURIER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COURIER_TSAN "Build with ThreadSanitizer (tools/tsan)" OFF)
# The Python module is not tested under the sanitizers (tests/python), so a
# sanitized build need not spend minutes compiling it.
option(COURIER_PYTHON "Build the Python module when pybind11 is found (tools/python)" ON)
option(COURIER_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(COURIER_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see tools/fuzz)" OFF)
option(COURIER_DEBUG_INFO "Release builds carry debug info (-g), for gdb (tools/gdb)" ON)
set(COURIER_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
    CACHE PATH "Reference data (TSPLIB, Moving AI maps)")

find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS headers graph)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

if(COURIER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COURIER_TSAN)
  if(COURIER_SANITIZE)
    message(FATAL_ERROR "COURIER_TSAN and COURIER_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# The pinned outputs (scenarios/regression, docs/results) are byte-exact, so
# the compiler may not fuse a * b + c into one fused multiply-add (rounded
# once, not twice) where the target has one. x86-64's baseline has no FMA:
# there this changes no instruction, elsewhere it keeps the same bytes.
add_compile_options(-ffp-contract=off)

# The binary tools/run builds (Release) can be debugged as tools/gdb/README.md
# says: -g adds debug sections and leaves the generated code as it is.
if(COURIER_DEBUG_INFO)
  add_compile_options($<$<CONFIG:Release>:-g>)
endif()

# Warnings are set per target, so that third-party headers stay theirs.
function(courier_warnings target)
  # -Wno-restrict: g++ 12 reports false -Wrestrict errors inside libstdc++'s
  # std::string operator+ at -O3 (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                         $<$<BOOL:${COURIER_WERROR}>:-Werror>)
endfunction()

add_subdirectory(scheduling)
add_subdirectory(planners)
add_subdirectory(sim)
add_subdirectory(tools)
if(COURIER_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(doctest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(COURIER_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(tools/benchmarks)
endif()
