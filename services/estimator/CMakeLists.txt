# curvetrack-estimator: the TrackingEkf over DDS. The logic (Estimator, parameters) has no DDS, the
# message conversions no DDS entity; both are tested in tests/services/estimator.
curvetrack_add_library(curvetrack_estimator_lib
  SOURCES estimator_params.cpp estimator.cpp
  DEPS curvetrack_estimation curvetrack_config curvetrack_core)
target_include_directories(curvetrack_estimator_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_library(curvetrack_estimator_messages SOURCES estimator_messages.cpp
  DEPS curvetrack_estimator_lib curvetrack_msgs curvetrack_time)
curvetrack_add_library(curvetrack_estimator_node SOURCES estimator_node.cpp
  DEPS curvetrack_estimator_lib curvetrack_estimator_messages curvetrack_vehicle_state_message curvetrack_service curvetrack_dds)
curvetrack_add_executable(curvetrack-estimator SOURCES main.cpp DEPS curvetrack_estimator_node)
