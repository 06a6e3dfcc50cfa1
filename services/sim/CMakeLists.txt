# curvetrack-sim: simulated vehicles, wind, sensors, lockstep /clock. The logic (Simulator,
# KinematicVehicle, LockstepBarrier, the run summary, parameters) is a library without DDS, the
# message conversions another (IDL types, no DDS entity), both tested in tests/services/sim.
curvetrack_add_library(curvetrack_sim_lib
  SOURCES sim_params.cpp kinematic_vehicle.cpp sim.cpp lockstep_barrier.cpp loop_timing.cpp run_summary.cpp
  DEPS curvetrack_aircraft curvetrack_model curvetrack_path curvetrack_config curvetrack_names curvetrack_core)
target_include_directories(curvetrack_sim_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_library(curvetrack_sim_messages SOURCES sim_messages.cpp
  DEPS curvetrack_sim_lib curvetrack_vehicle_state_message curvetrack_msgs curvetrack_time)
curvetrack_add_library(curvetrack_sim_node
  SOURCES sim_node.cpp
  DEPS curvetrack_sim_lib curvetrack_sim_messages curvetrack_path_message curvetrack_service curvetrack_dds curvetrack_metrics)
curvetrack_add_executable(curvetrack-sim SOURCES main.cpp DEPS curvetrack_sim_node)
