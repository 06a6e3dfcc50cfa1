# Build helpers shared by every folder, so each component's CMakeLists.txt stays a few lines.

# Add every immediate child folder of DIR that has a CMakeLists.txt (components are added by
# creating their folder; no central list to edit).
# CURVETRACK_COMPONENTS (a developer option, e.g. "core;names;service;dds"): when set, only folders of
# those names are added — to build one part while another is half-written.
set(CURVETRACK_COMPONENTS "" CACHE STRING "Only add the folders of these names (empty: all)")
function(curvetrack_add_subdirectories dir)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*)
  list(SORT children)
  foreach(child ${children})
    if(CURVETRACK_COMPONENTS AND NOT child IN_LIST CURVETRACK_COMPONENTS)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()

# curvetrack_add_library(NAME SOURCES a.cpp ... [DEPS target ...])
# A static library under common/; headers are included as "<folder>/<header>.hpp" from common/.
function(curvetrack_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/common)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR}/common)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# curvetrack_add_executable(NAME SOURCES main.cpp ... [DEPS target ...])
# A service or tool: lands in build/bin/ and installs to bin/.
function(curvetrack_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# The test sets of the sanitizer builds (deploy/run-tests.sh --sanitize, docs/testing.md), as CTest
# labels: "asan" (ASan + UBSan): every unit test but those labelled slow, and the integration tests
# that opt in with LABELS ... asan (those whose executables are few: the whole tree's sanitizer
# build of every executable would not fit CI, docs/testing.md); "tsan":
# the unit tests of the DDS layer, the service library and the services (tests/ folders matching
# CURVETRACK_TSAN_FOLDERS). Each set also gets a target that builds just it: tests-asan, tests-tsan.
set(CURVETRACK_TSAN_FOLDERS "^(common/dds|common/service|services/.+)$")

# curvetrack_add_gtest(NAME SOURCES a.cpp ... [DEPS target ...] [LABELS unit|integration [slow] [asan]] [TIMEOUT s])
# A GoogleTest executable in build/tests/, its cases registered with CTest one by one, labelled
# with LABELS (default unit), its folder under tests/ (e.g. common/dds) and its sanitizer sets.
function(curvetrack_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  list(APPEND ARG_LABELS ${folder})
  if("unit" IN_LIST ARG_LABELS AND NOT "slow" IN_LIST ARG_LABELS AND NOT "asan" IN_LIST ARG_LABELS)
    list(APPEND ARG_LABELS asan)
  endif()
  if("asan" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY CURVETRACK_TESTS_asan ${name})
  endif()
  if("unit" IN_LIST ARG_LABELS AND folder MATCHES "${CURVETRACK_TSAN_FOLDERS}")
    list(APPEND ARG_LABELS tsan)
    set_property(GLOBAL APPEND PROPERTY CURVETRACK_TESTS_tsan ${name})
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} curvetrack_test_support GTest::gtest GTest::gmock GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60  # listing the cases of a sanitizer build on a loaded machine can take seconds
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  # The labels are set after discovery: CMake 3.25's discovery splits a list-valued property.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file}
    "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

# curvetrack_add_benchmark(NAME SOURCES a.cpp ... [DEPS target ...]): a Google Benchmark in build/bench/.
function(curvetrack_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

# curvetrack_uses_regex(a.cpp ...): sources (of the current folder) that include <regex>. GCC 12 at
# -O1 with ASan warns falsely inside libstdc++'s <regex> (-Wmaybe-uninitialized on std::function's
# move in _NFA::_M_insert_*): there it stays a warning, not an error; other builds keep it an error.
function(curvetrack_uses_regex)
  if(CURVETRACK_SANITIZE STREQUAL "address")
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -Wno-error=maybe-uninitialized)
  endif()
endfunction()
