# curvetrack-replay FILE: republishes a recording with its original timing (or --rate X / --fast),
# byte for byte, with the recorded types and QoS. The plan (channels, schedule) has no DDS and is
# tested in tests/services/replay; the node is exercised by tests/integration/tools.
curvetrack_add_library(curvetrack_replay_lib
  SOURCES replay_plan.cpp replay_params.cpp
  DEPS curvetrack_recorder_lib curvetrack_mcap curvetrack_config curvetrack_names curvetrack_core)
target_include_directories(curvetrack_replay_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_library(curvetrack_replay_node SOURCES replay_node.cpp
  DEPS curvetrack_replay_lib curvetrack_service curvetrack_dds)
curvetrack_add_executable(curvetrack-replay SOURCES main.cpp DEPS curvetrack_replay_node)
