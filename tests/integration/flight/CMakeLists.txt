# Multi-process tests of the flight services (planner, controller, learner, launcher) with the
# sim and estimator, over Fast DDS in lockstep. A test whose executables are not built is skipped.
curvetrack_add_gtest(test_integration_flight
  SOURCES test_flight.cpp test_launch.cpp test_launch_knobs.cpp
  DEPS curvetrack_dds curvetrack_time curvetrack_mcap curvetrack_test_process yaml-cpp
  LABELS integration
  TIMEOUT 120)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-learner)
  if(TARGET ${dep})
    add_dependencies(test_integration_flight ${dep})
  endif()
endforeach()
curvetrack_uses_regex(test_flight.cpp test_launch.cpp test_launch_knobs.cpp test_recording.cpp)

# 20 short lockstep flights, each recorded: the recording holds every sample the run published.
curvetrack_add_gtest(test_integration_recording
  SOURCES test_recording.cpp
  DEPS curvetrack_mcap curvetrack_test_process
  LABELS integration
  TIMEOUT 600)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-estimator curvetrack-sim curvetrack-recorder)
  if(TARGET ${dep})
    add_dependencies(test_integration_recording ${dep})
  endif()
endforeach()
