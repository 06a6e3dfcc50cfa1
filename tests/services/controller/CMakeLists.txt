curvetrack_add_gtest(test_controller_service
  SOURCES test_controller.cpp
  DEPS curvetrack_controller_lib curvetrack_model curvetrack_learning)
# Its own binary: it replaces the global operator new to count allocations.
curvetrack_add_gtest(test_controller_no_allocation
  SOURCES test_controller_no_allocation.cpp
  DEPS curvetrack_controller_lib curvetrack_model curvetrack_learning)
