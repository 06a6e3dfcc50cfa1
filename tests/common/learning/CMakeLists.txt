curvetrack_add_gtest(test_learning
  SOURCES test_lqr.cpp test_batch.cpp test_policy_evaluation.cpp test_policy_iteration.cpp test_policy_file.cpp
          test_closed_loop.cpp test_default_configuration.cpp test_safeguarded_improvement.cpp test_irl_sampler.cpp
  DEPS curvetrack_learning)
