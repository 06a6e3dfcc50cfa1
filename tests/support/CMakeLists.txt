# Test support: child processes and shell commands for tests that run real executables.
add_library(curvetrack_test_process STATIC process.cpp command.cpp)
target_link_libraries(curvetrack_test_process PUBLIC curvetrack_test_support)
