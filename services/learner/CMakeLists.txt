# curvetrack-learner (ground station): IRL policy iteration over the samples of one or many
# vehicles, the policy published latched, episodes orchestrated through sim/command, checkpoints.
# The logic, TrainingSupervisor included, is a library without DDS (tests/services/learner).
curvetrack_add_library(curvetrack_learner_lib
  SOURCES learner_params.cpp learner.cpp learner_messages.cpp episode_scheduler.cpp checkpoint.cpp admissibility_probe.cpp
          training_supervisor.cpp
  DEPS curvetrack_learning curvetrack_control curvetrack_path curvetrack_path_message curvetrack_config curvetrack_time curvetrack_msgs curvetrack_log curvetrack_core yaml-cpp)
target_include_directories(curvetrack_learner_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_executable(curvetrack-learner
  SOURCES main.cpp learner_node.cpp
  DEPS curvetrack_learner_lib curvetrack_service curvetrack_dds curvetrack_time)
