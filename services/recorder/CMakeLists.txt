# curvetrack-recorder: the contract's topics into MCAP (schemas: self-contained OMG IDL; channels:
# CDR with the DDS QoS in the metadata). The logic (topic filter, recording writer, parameters) has
# no DDS and is tested in tests/services/recorder; the node is exercised by tests/integration/tools.
curvetrack_add_library(curvetrack_recorder_lib
  SOURCES topic_filter.cpp topic_selection.cpp recording_writer.cpp recorder_params.cpp
  DEPS curvetrack_mcap curvetrack_dds curvetrack_config curvetrack_names curvetrack_msgs curvetrack_core)
target_include_directories(curvetrack_recorder_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_library(curvetrack_recorder_node SOURCES recorder_node.cpp
  DEPS curvetrack_recorder_lib curvetrack_service curvetrack_dds)
curvetrack_add_executable(curvetrack-recorder SOURCES main.cpp DEPS curvetrack_recorder_node)
