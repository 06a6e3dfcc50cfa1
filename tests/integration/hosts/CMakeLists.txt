# Hosts in launch files (issue 12): bad host entries, dry runs, an ssh host through a stand-in for
# ssh, and netns hosts in network namespaces the launcher makes (root only; skipped otherwise).
curvetrack_add_gtest(test_integration_hosts
  SOURCES test_launch_hosts.cpp
  DEPS curvetrack_test_process
  LABELS integration
  TIMEOUT 300)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-estimator curvetrack-sim)
  if(TARGET ${dep})
    add_dependencies(test_integration_hosts ${dep})
  endif()
endforeach()
curvetrack_uses_regex(test_launch_hosts.cpp)

# The ground/vehicle split (deploy/launch/split_flight*.yaml) against the one-host flight.
curvetrack_add_gtest(test_integration_split_flight
  SOURCES test_split_flight.cpp
  DEPS curvetrack_mcap curvetrack_test_process
  LABELS integration
  TIMEOUT 600)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-estimator curvetrack-sim curvetrack-recorder curvetrack-topic
    curvetrack-learner)
  if(TARGET ${dep})
    add_dependencies(test_integration_split_flight ${dep})
  endif()
endforeach()

# Network faults on the split's link (nftables in the vehicle's namespace) during a realtime flight.
# Realtime flights: labelled slow, so not in the ASan set (a sanitizer build's realtime loop is
# another measurement).
curvetrack_add_gtest(test_integration_link_faults
  SOURCES test_link_faults.cpp
  DEPS curvetrack_mcap curvetrack_metrics curvetrack_dds curvetrack_test_process
  LABELS integration slow
  TIMEOUT 300)
foreach(dep curvetrack-planner curvetrack-controller curvetrack-estimator curvetrack-sim curvetrack-recorder curvetrack-mcap-info
    curvetrack-learner)
  if(TARGET ${dep})
    add_dependencies(test_integration_link_faults ${dep})
  endif()
endforeach()

# The paper experiment (run.py --quick --no-flight-learning) on netns hosts against one host.
curvetrack_add_gtest(test_integration_split_experiment
  SOURCES test_split_experiment.cpp
  DEPS curvetrack_test_process
  LABELS integration slow
  TIMEOUT 600)
foreach(dep curvetrack-planner curvetrack-sim curvetrack-estimator curvetrack-controller curvetrack-learner
            curvetrack-recorder curvetrack-report)
  if(TARGET ${dep})
    add_dependencies(test_integration_split_experiment ${dep})
  endif()
endforeach()
