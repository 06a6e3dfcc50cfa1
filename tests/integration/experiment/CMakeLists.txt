# The paper experiment's pipeline end to end (deploy/experiments/paper/run.py --quick): both phases,
# the recorder and the report, with real processes over DDS in lockstep. Skipped when an executable
# it needs is not built.
curvetrack_add_gtest(test_integration_experiment
  SOURCES test_experiment.cpp
  DEPS curvetrack_test_process
  LABELS integration slow
  TIMEOUT 180)
foreach(dep curvetrack-planner curvetrack-sim curvetrack-estimator curvetrack-controller curvetrack-learner
            curvetrack-recorder curvetrack-report)
  if(TARGET ${dep})
    add_dependencies(test_integration_experiment ${dep})
  endif()
endforeach()
curvetrack_uses_regex(test_experiment.cpp)

# deploy/experiments/sweep/run.py over curvetrack-offline fly (no DDS): option errors, a two-condition sweep.
curvetrack_add_gtest(test_integration_sweep
  SOURCES test_sweep.cpp
  DEPS curvetrack_test_process
  LABELS integration
  TIMEOUT 200)
if(TARGET curvetrack-offline)
  add_dependencies(test_integration_sweep curvetrack-offline)
endif()
