# IRL policy iteration (docs/algorithm.md section 7) and the closed-loop machinery it trains with:
# samples and batches, the two evaluation rules, LQR, episodes, evaluation, policy/training files.
curvetrack_add_library(curvetrack_learning
  SOURCES irl_sample.cpp policy_evaluation.cpp lqr.cpp closed_loop.cpp tracking_evaluation.cpp
          policy_iteration.cpp yaml_fields.cpp policy_file.cpp training_config.cpp safeguarded_improvement.cpp
          irl_sampler.cpp
  DEPS curvetrack_control curvetrack_model curvetrack_path curvetrack_time curvetrack_core Eigen3::Eigen yaml-cpp)
