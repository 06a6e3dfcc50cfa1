curvetrack_add_gtest(test_mcap_info SOURCES test_mcap_info.cpp DEPS curvetrack_mcap curvetrack_test_process)
target_include_directories(test_mcap_info PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/mcap)
add_dependencies(test_mcap_info curvetrack-mcap-info)
