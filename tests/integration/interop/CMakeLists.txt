# Other participants on the domain, over real processes: hostile samples (malformed fields) that
# a service must survive and count.
curvetrack_add_gtest(test_integration_interop
  SOURCES test_hostile_samples.cpp
  DEPS curvetrack_test_process
  LABELS integration
  TIMEOUT 180)
add_dependencies(test_integration_interop curvetrack-dds-probe curvetrack-controller curvetrack-topic)
