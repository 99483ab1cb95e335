cmake_minimum_required(VERSION 3.20)
project(glassbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLASSBENCH_BUILD_TESTS "Build the test suite" ON)
option(GLASSBENCH_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GlassbenchDependencies)
include(GlassbenchWarnings)

add_subdirectory(scene)
add_subdirectory(raytrace)
add_subdirectory(apps)

if(GLASSBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLASSBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
