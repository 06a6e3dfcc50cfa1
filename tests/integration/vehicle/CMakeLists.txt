# The vehicle side over real processes in lockstep: curvetrack-sim + curvetrack-estimator + a
# scripted stand-in controller (curvetrack-scripted-commander), which records truth and state.
add_executable(curvetrack-scripted-commander scripted_commander.cpp)
target_link_libraries(curvetrack-scripted-commander PRIVATE curvetrack_dds)
set_target_properties(curvetrack-scripted-commander PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Also in the ASan + UBSan set: the sim and the estimator, the two services of the vehicle side.
curvetrack_add_gtest(test_integration_vehicle
  SOURCES test_vehicle_lockstep.cpp
  DEPS curvetrack_test_process
  LABELS integration asan
  TIMEOUT 120)
add_dependencies(test_integration_vehicle curvetrack-sim curvetrack-estimator curvetrack-scripted-commander)
curvetrack_uses_regex(test_vehicle_lockstep.cpp)
