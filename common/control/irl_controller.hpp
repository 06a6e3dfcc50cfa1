// The learned policy as a Controller: V = W' sigma(x_e), u = u_bar - lam tanh(g_e' grad V / (2 lam r))
// (docs/algorithm.md section 6). Never clips: the tanh keeps every command inside the box.
#pragma once

#include <memory>

#include "control/controller.hpp"
#include "control/cost.hpp"
#include "control/critic_basis.hpp"
#include "control/tanh_policy.hpp"

namespace curvetrack::control {

// What defines a learned policy (what a policy file and the Policy topic carry).
struct CriticPolicy {
  std::shared_ptr<const CriticBasis> basis;
  Eigen::VectorXd weights;
  CostWeights cost;
  InputBox box;

  // Throws std::invalid_argument: no basis, weight count != basis size, non-finite weights,
  // invalid cost or box.
  void validate() const;
  // The policy command at error e around the feed-forward u_bar.
  PolicyCommand command(const Eigen::Vector3d& e, const Eigen::Vector2d& u_bar) const;
  // The same around the paper's feed-forward (v_d, v_d kappa_d).
  PolicyCommand command(const Eigen::Vector3d& e, double v_d, double kappa_d) const;
};

class IrlController final : public Controller {
 public:
  explicit IrlController(CriticPolicy policy);
  ControllerKind kind() const override { return ControllerKind::kIrl; }
  const InputBox& box() const override { return policy_.box; }
  ControlCommand compute(const ControlContext& context) override;
  const CriticPolicy& policy() const { return policy_; }

 private:
  CriticPolicy policy_;
};

}  // namespace curvetrack::control
