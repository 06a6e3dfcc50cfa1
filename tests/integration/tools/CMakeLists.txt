# The DDS tools as real processes: curvetrack-recorder, -replay and -topic against the probe's
# published traffic, the recordings checked by our readers and by @mcap/core and Foxglove's message
# libraries (tests/tools).
curvetrack_add_gtest(test_integration_tools
  SOURCES test_tools.cpp
  DEPS curvetrack_mcap curvetrack_dds curvetrack_cdr curvetrack_test_process
  LABELS integration
  TIMEOUT 120)
add_dependencies(test_integration_tools curvetrack-dds-probe curvetrack-recorder curvetrack-replay curvetrack-topic
  curvetrack-mcap-info)
