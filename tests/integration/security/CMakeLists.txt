# DDS Security (issue 12): the keystore of deploy/security/make-keystore.sh, a secure lockstep
# flight against the plain one, strangers and identities without permission, spoiled keystores.
curvetrack_add_gtest(test_integration_security
  SOURCES test_security.cpp
  DEPS curvetrack_dds curvetrack_mcap curvetrack_test_process
  LABELS integration
  TIMEOUT 400)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-estimator curvetrack-sim curvetrack-recorder curvetrack-topic
    curvetrack-learner curvetrack-dds-probe)
  if(TARGET ${dep})
    add_dependencies(test_integration_security ${dep})
  endif()
endforeach()
