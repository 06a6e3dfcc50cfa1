curvetrack_add_gtest(test_report SOURCES test_report.cpp DEPS curvetrack_report_lib curvetrack_test_process)
# xml_check.hpp (SVG well-formedness) is shared with the plot tests.
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/plot)
add_dependencies(test_report curvetrack-report)
