curvetrack_add_gtest(test_dds SOURCES test_qos.cpp test_time_msg.cpp test_node.cpp DEPS curvetrack_dds curvetrack_test_process)
