cmake_minimum_required(VERSION 3.18)
project(curvetrack VERSION 0.1.0 DESCRIPTION "Learned, constraint-aware path tracking for fixed-wing UAVs over Fast DDS" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CURVETRACK_BUILD_TESTS "Build the GoogleTest unit and integration tests" ON)
option(CURVETRACK_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # DDS Security: the keystore checks (common/dds/security.cpp)

include(GNUInstallDirs)
include(cmake/CurvetrackHelpers.cmake)

# Warnings are errors in our code (the generated IDL code is built with -w and its headers are
# system headers: not ours to fix). Off only for a compiler the project is not tested with.
option(CURVETRACK_WERROR "Treat compiler warnings in our code as errors" ON)
add_compile_options(-Wall -Wextra)
if(CURVETRACK_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizer builds (deploy/run-tests.sh --sanitize address|thread, docs/testing.md): the whole tree,
# generated code included, with frame pointers for readable stacks.
set(CURVETRACK_SANITIZE "" CACHE STRING "Sanitizers: address (ASan + UBSan), thread (TSan), or empty")
if(CURVETRACK_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(CURVETRACK_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT CURVETRACK_SANITIZE STREQUAL "")
  message(FATAL_ERROR "CURVETRACK_SANITIZE: '${CURVETRACK_SANITIZE}' is not one of address, thread (or empty)")
endif()

add_subdirectory(idl)
curvetrack_add_subdirectories(common)
if(CURVETRACK_SANITIZE STREQUAL "thread" AND TARGET curvetrack_dds)
  # TSan does not intercept pthread_mutex_clocklock (Fast DDS' timed mutexes): a forwarding
  # definition in every executable that uses Fast DDS (deploy/sanitizers/tsan_clocklock.cpp says why).
  target_sources(curvetrack_dds PRIVATE ${PROJECT_SOURCE_DIR}/deploy/sanitizers/tsan_clocklock.cpp)
  target_link_options(curvetrack_dds INTERFACE -Wl,--undefined=pthread_mutex_clocklock
                      -Wl,--export-dynamic-symbol=pthread_mutex_clocklock)
endif()
curvetrack_add_subdirectories(services)
install(DIRECTORY deploy/profiles deploy/paths deploy/policies deploy/training DESTINATION ${CMAKE_INSTALL_DATADIR}/curvetrack OPTIONAL)

if(CURVETRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
