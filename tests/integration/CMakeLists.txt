# Integration tests: real executables talking over Fast DDS on the localhost profile.
add_executable(curvetrack-dds-probe dds_probe.cpp)
target_link_libraries(curvetrack-dds-probe PRIVATE curvetrack_dds curvetrack_test_support)

# Also in the ASan + UBSan set (deploy/run-tests.sh --sanitize address): one probe executable.
curvetrack_add_gtest(test_integration_dds
  SOURCES test_dds_contract.cpp
  DEPS curvetrack_dds curvetrack_test_process
  LABELS integration asan
  TIMEOUT 120)
add_dependencies(test_integration_dds curvetrack-dds-probe)

# Two simulated hosts in network namespaces (root only; skipped otherwise).
curvetrack_add_gtest(test_integration_multi_host
  SOURCES test_multi_host.cpp
  DEPS curvetrack_test_process
  LABELS integration
  TIMEOUT 120)
add_dependencies(test_integration_multi_host curvetrack-dds-probe)
add_subdirectory(vehicle)
add_subdirectory(flight)
add_subdirectory(tools)
add_subdirectory(experiment)
add_subdirectory(replay_learning)
add_subdirectory(interop)
add_subdirectory(hosts)
add_subdirectory(security)
