# curvetrack-offline: one process, no DDS — episodes, training and evaluation on the kinematic model.
# The commands live in a library so tests run them in-process (main.cpp only forwards argv).
# `fly` runs the services' own logic classes (sim, estimator, controller) in one process.
add_library(curvetrack_offline_commands STATIC offline_commands.cpp flight_loop.cpp flight_metrics.cpp fly_command.cpp)
target_include_directories(curvetrack_offline_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(curvetrack_offline_commands PUBLIC curvetrack_learning curvetrack_control curvetrack_model curvetrack_path
  curvetrack_sim_messages curvetrack_estimator_messages curvetrack_vehicle_state_message curvetrack_path_message curvetrack_controller_lib curvetrack_mission_planner_lib curvetrack_metrics curvetrack_log)
curvetrack_add_executable(curvetrack-offline SOURCES main.cpp DEPS curvetrack_offline_commands)
