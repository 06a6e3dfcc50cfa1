curvetrack_add_gtest(test_time SOURCES test_time_point.cpp test_clock.cpp test_rate.cpp test_stepper.cpp DEPS curvetrack_time)
