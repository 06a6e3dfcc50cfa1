# curvetrack-topic: list / echo / hz / info, like `ros2 topic`. The views (summaries, rates, echo
# printing through the IDL) have no DDS and are tested in tests/services/topic.
curvetrack_add_library(curvetrack_topic_lib
  SOURCES topic_views.cpp topic_command.cpp
  DEPS curvetrack_cdr curvetrack_dds curvetrack_config curvetrack_names curvetrack_msgs curvetrack_core)
target_include_directories(curvetrack_topic_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_library(curvetrack_topic_node SOURCES topic_node.cpp
  DEPS curvetrack_topic_lib curvetrack_service curvetrack_dds)
curvetrack_add_executable(curvetrack-topic SOURCES main.cpp DEPS curvetrack_topic_node)
