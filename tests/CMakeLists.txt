# Tests mirror the source tree: tests/idl/, tests/common/<lib>/, tests/services/<service>/; integration/
# starts real executables over Fast DDS; bench/ holds the benchmarks (not run by ctest).
add_library(curvetrack_test_support INTERFACE)
target_include_directories(curvetrack_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(curvetrack_test_support INTERFACE
  CURVETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CURVETRACK_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  CURVETRACK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/support/CMakeLists.txt)
  add_subdirectory(support)
endif()

add_subdirectory(idl)
curvetrack_add_subdirectories(common)
curvetrack_add_subdirectories(services)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
if(CURVETRACK_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# tests-asan, tests-tsan: build only the tests (and the executables they start) of one sanitizer
# set; see curvetrack_add_gtest.
foreach(set asan tsan)
  get_property(members GLOBAL PROPERTY CURVETRACK_TESTS_${set})
  add_custom_target(tests-${set})
  if(members)
    add_dependencies(tests-${set} ${members})
  endif()
endforeach()
