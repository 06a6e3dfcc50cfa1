curvetrack_add_gtest(test_metrics SOURCES test_metrics.cpp test_gaps.cpp DEPS curvetrack_metrics)
