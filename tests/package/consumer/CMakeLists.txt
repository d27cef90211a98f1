# A project outside courier's source tree, built against an installed courier
# (tests/package/package_test.cmake configures it with CMAKE_PREFIX_PATH set
# to the install prefix). What a researcher's own project looks like.
cmake_minimum_required(VERSION 3.25)
project(courier_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(courier 0.1 REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE courier::scheduling courier::sim courier::cli)
