# Issue 6: the IRL samples of a live training, recorded and replayed into a fresh learner
# (training off), give the same learned weights. Real processes over Fast DDS, in lockstep.
curvetrack_add_gtest(test_integration_replay_learning
  SOURCES test_replay_learning.cpp
  DEPS curvetrack_test_process
  LABELS integration
  TIMEOUT 180)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-sim curvetrack-learner curvetrack-recorder curvetrack-replay)
  if(TARGET ${dep})
    add_dependencies(test_integration_replay_learning ${dep})
  endif()
endforeach()
curvetrack_uses_regex(test_replay_learning.cpp)
