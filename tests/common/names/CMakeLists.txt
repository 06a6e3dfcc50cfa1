curvetrack_add_gtest(test_names SOURCES test_names.cpp DEPS curvetrack_names)
