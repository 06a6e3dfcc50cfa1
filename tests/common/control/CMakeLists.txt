curvetrack_add_gtest(test_control
  SOURCES test_lemma1.cpp test_error_dynamics.cpp test_cost.cpp test_hamiltonian.cpp test_critic_basis.cpp test_baselines.cpp test_npfg.cpp test_feedforward.cpp test_lag_lead.cpp
  DEPS curvetrack_control curvetrack_model curvetrack_path)
