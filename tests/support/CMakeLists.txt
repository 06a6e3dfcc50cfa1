# Test support: child processes for integration tests.
add_library(curvetrack_test_process STATIC process.cpp)
target_link_libraries(curvetrack_test_process PUBLIC curvetrack_test_support)
