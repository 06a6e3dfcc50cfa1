# curvetrack-planner: validates a mission (path file + vehicle box) and publishes mission/path latched.
curvetrack_add_library(curvetrack_mission_planner_lib
  SOURCES mission_planner_params.cpp mission_planner.cpp
  DEPS curvetrack_path curvetrack_config curvetrack_msgs curvetrack_core)
target_include_directories(curvetrack_mission_planner_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_executable(curvetrack-planner
  SOURCES main.cpp mission_planner_node.cpp
  DEPS curvetrack_mission_planner_lib curvetrack_service curvetrack_dds)
