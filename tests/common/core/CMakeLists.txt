curvetrack_add_gtest(test_core SOURCES test_angles.cpp test_input_box.cpp DEPS curvetrack_core)
