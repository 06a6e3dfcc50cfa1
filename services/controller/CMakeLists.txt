# curvetrack-controller (onboard): VTP from the latched path and its clock, the controller kind of
# its parameters, command + tracking + one IRL sample per interval, policy updates checked and swapped.
curvetrack_add_library(curvetrack_controller_lib
  SOURCES controller_params.cpp controller.cpp
  DEPS curvetrack_learning curvetrack_control curvetrack_estimation curvetrack_path curvetrack_path_message curvetrack_config curvetrack_names curvetrack_time curvetrack_msgs curvetrack_core)
target_include_directories(curvetrack_controller_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_executable(curvetrack-controller
  SOURCES main.cpp controller_node.cpp
  DEPS curvetrack_controller_lib curvetrack_vehicle_state_message curvetrack_service curvetrack_dds curvetrack_time)
