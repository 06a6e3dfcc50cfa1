# The paper's control law (docs/algorithm.md sections 3-6, 8): Frenet error, feed-forward and bounds,
# cost, the tanh policy, critic bases, and the controllers (learned policy and baselines).
curvetrack_add_library(curvetrack_control
  SOURCES frenet.cpp feedforward.cpp cost.cpp tanh_policy.cpp critic_basis.cpp
          irl_controller.cpp baselines.cpp npfg.cpp controller_factory.cpp lag_lead.cpp
  DEPS curvetrack_core curvetrack_path Eigen3::Eigen)
