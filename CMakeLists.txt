cmake_minimum_required(VERSION 3.25)
project(PayloadStudio VERSION 0.1.5 DESCRIPTION "Maximum payload of robot arms by optimal control" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAYLOAD_BUILD_GUI "Build the Qt 6 + Qwt application and widgets" ON)
option(PAYLOAD_BUILD_TESTS "Build the test suite" ON)
option(PAYLOAD_BUILD_BENCH "Build the benchmarks in tests/bench" ON)

option(PAYLOAD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; scripts/fuzz.sh)" OFF)

include(PayloadCompiler)

if(PAYLOAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PAYLOAD_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # Everything instrumented for coverage and sanitizers; the fuzz executables add the libFuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()

add_subdirectory(core)
if(PAYLOAD_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(PAYLOAD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PAYLOAD_BUILD_TESTS OR PAYLOAD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
